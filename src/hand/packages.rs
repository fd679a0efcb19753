//! ROS packages: where a URDF's `package://NAME/PATH` names a file.
//!
//! As ROS resolves it (`rospack find NAME`, which `resource_retriever` uses): `NAME` is the
//! package whose folder holds a `package.xml` with `<name>NAME</name>` (or, for an old rosbuild
//! package, a `manifest.xml` in a folder called `NAME`), found by crawling the folders of
//! `ROS_PACKAGE_PATH` in their order, the first found winning; the crawl does not descend into
//! a package, nor into a folder holding `CATKIN_IGNORE` or `rospack_nosubdirs`. `PATH` is then
//! relative to the package's folder. Packages given explicitly ([`Packages::add`], the command
//! line's `--package NAME=DIR`) come before the search path.

use std::collections::{HashMap, VecDeque};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The most folders one crawl of the search path looks at: a search path that names the root
/// of a large file system ends with an error instead of running for hours.
pub const MAX_CRAWLED_FOLDERS: usize = 100_000;

/// How deep below a search-path entry a package may lie.
pub const MAX_CRAWL_DEPTH: usize = 16;

/// The URL scheme of a file in a ROS package.
pub const PACKAGE_SCHEME: &str = "package://";

/// The ROS packages a hand's `package://` paths are resolved in: explicit `NAME → folder`
/// entries, then the folders of a search path crawled as ROS does (module documentation).
#[derive(Debug, Default)]
pub struct Packages {
    explicit: Vec<(String, PathBuf)>,
    search_path: Vec<PathBuf>,
    /// Packages already looked up on the search path (`None`: not there).
    found: Mutex<HashMap<String, Option<PathBuf>>>,
}

impl Packages {
    /// No packages at all.
    pub fn none() -> Self {
        Packages::default()
    }

    /// The search path of the environment variable `ROS_PACKAGE_PATH` (folders separated by
    /// `:`, `;` on Windows), as ROS 1 reads it.
    pub fn from_env() -> Self {
        let search_path = std::env::var_os("ROS_PACKAGE_PATH")
            .map(|v| {
                std::env::split_paths(&v)
                    .filter(|p| !p.as_os_str().is_empty())
                    .collect()
            })
            .unwrap_or_default();
        Packages::with_search_path(search_path)
    }

    /// Packages found by crawling `folders`.
    pub fn with_search_path(folders: Vec<PathBuf>) -> Self {
        Packages {
            search_path: folders,
            ..Packages::default()
        }
    }

    /// Gives package `name` the folder `dir`, before the search path; a later entry for the
    /// same name replaces an earlier one.
    pub fn add(&mut self, name: &str, dir: PathBuf) {
        self.explicit.retain(|(n, _)| n != name);
        self.explicit.push((name.to_string(), dir));
    }

    /// The file a `package://NAME/PATH` URL names; an error says what is wrong (no package
    /// name or path, an unknown package).
    pub fn resolve(&self, url: &str) -> Result<PathBuf, String> {
        let rest = url
            .strip_prefix(PACKAGE_SCHEME)
            .ok_or_else(|| format!("`{url}` is not a {PACKAGE_SCHEME} URL"))?;
        let (name, path) = rest.split_once('/').unwrap_or((rest, ""));
        // ROS joins the package's folder and the rest as strings: `//x` stays inside it.
        let path = path.trim_start_matches('/');
        if name.is_empty() || path.is_empty() {
            return Err(format!(
                "`{url}` must be {PACKAGE_SCHEME}NAME/PATH, a file PATH inside package NAME"
            ));
        }
        let folder = self.folder(name)?;
        Ok(folder.join(path))
    }

    /// The folder of package `name`.
    fn folder(&self, name: &str) -> Result<PathBuf, String> {
        if let Some((_, dir)) = self.explicit.iter().rev().find(|(n, _)| n == name) {
            return Ok(dir.clone());
        }
        let mut found = self.found.lock().unwrap_or_else(|e| e.into_inner());
        if !found.contains_key(name) {
            let folder = crawl(&self.search_path, name)?;
            found.insert(name.to_string(), folder);
        }
        found[name].clone().ok_or_else(|| {
            let given: Vec<&str> = self.explicit.iter().map(|(n, _)| n.as_str()).collect();
            format!(
                "ROS package `{name}` not found: it is not among the packages given ({}) and not under ROS_PACKAGE_PATH ({}); give its folder with --package {name}=DIR",
                if given.is_empty() { "none".to_string() } else { given.join(", ") },
                if self.search_path.is_empty() {
                    "unset".to_string()
                } else {
                    std::env::join_paths(&self.search_path)
                        .map(|p| p.to_string_lossy().into_owned())
                        .unwrap_or_default()
                }
            )
        })
    }
}

/// The first package `name` under the folders of `search_path`, breadth-first within each, in
/// their order (see the module documentation).
fn crawl(search_path: &[PathBuf], name: &str) -> Result<Option<PathBuf>, String> {
    let mut visited = std::collections::HashSet::new();
    for root in search_path {
        let mut queue = VecDeque::from([(root.clone(), 0usize)]);
        while let Some((folder, depth)) = queue.pop_front() {
            let Ok(canonical) = folder.canonicalize() else {
                continue;
            };
            if !visited.insert(canonical) {
                continue;
            }
            if visited.len() > MAX_CRAWLED_FOLDERS {
                return Err(format!(
                    "ROS_PACKAGE_PATH holds more than {MAX_CRAWLED_FOLDERS} folders to search for package `{name}`: name the package's folder with --package {name}=DIR"
                ));
            }
            if let Some(package) = package_name(&folder) {
                if package == name {
                    return Ok(Some(folder));
                }
                continue;
            }
            if depth >= MAX_CRAWL_DEPTH
                || folder.join("CATKIN_IGNORE").exists()
                || folder.join("rospack_nosubdirs").exists()
            {
                continue;
            }
            let Ok(entries) = std::fs::read_dir(&folder) else {
                continue;
            };
            let mut children: Vec<PathBuf> = entries
                .filter_map(Result::ok)
                .filter(|e| !e.file_name().to_string_lossy().starts_with('.'))
                .map(|e| e.path())
                .filter(|p| p.is_dir())
                .collect();
            children.sort();
            queue.extend(children.into_iter().map(|c| (c, depth + 1)));
        }
    }
    Ok(None)
}

/// The name of the package whose folder is `folder`, if it is one: the `<name>` of its
/// `package.xml`, or the folder's name for a rosbuild `manifest.xml`.
fn package_name(folder: &Path) -> Option<String> {
    let manifest = folder.join("package.xml");
    if manifest.is_file() {
        let text =
            crate::format::read_text(&manifest, super::MAX_SIDECAR_BYTES, "a package.xml").ok()?;
        let document = roxmltree::Document::parse(&text).ok()?;
        let name = document
            .root_element()
            .children()
            .find(|n| n.has_tag_name("name"))?
            .text()?
            .trim()
            .to_string();
        return Some(name);
    }
    if folder.join("manifest.xml").is_file() {
        return folder.file_name().map(|n| n.to_string_lossy().into_owned());
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder(tag: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("tendongrasp-packages-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn package(at: &Path, name: &str) {
        std::fs::create_dir_all(at).unwrap();
        std::fs::write(
            at.join("package.xml"),
            format!("<package format=\"2\"><name>{name}</name><version>1.0.0</version></package>"),
        )
        .unwrap();
    }

    #[test]
    fn packages_are_found_by_their_manifest_name_in_search_order() {
        let root = folder("crawl");
        let (first, second) = (root.join("first"), root.join("second"));
        // The folder's name differs from the package's: the manifest decides.
        package(&first.join("src/hand_folder"), "my_hand");
        package(&second.join("my_hand"), "my_hand");
        // Nothing below a package or an ignored folder is a package.
        package(&first.join("src/hand_folder/nested"), "nested");
        package(&first.join("ignored/pkg"), "ignored_pkg");
        std::fs::write(first.join("ignored/CATKIN_IGNORE"), "").unwrap();
        let packages = Packages::with_search_path(vec![first.clone(), second]);
        assert_eq!(
            packages
                .resolve("package://my_hand/meshes/palm.stl")
                .unwrap(),
            first.join("src/hand_folder/meshes/palm.stl")
        );
        for hidden in ["nested", "ignored_pkg", "absent"] {
            let e = packages
                .resolve(&format!("package://{hidden}/a.stl"))
                .unwrap_err();
            assert!(e.contains(&format!("`{hidden}` not found")), "{e}");
        }
    }

    #[test]
    fn explicit_packages_come_first_and_bad_urls_are_errors() {
        let root = folder("explicit");
        package(&root.join("my_hand"), "my_hand");
        let mut packages = Packages::with_search_path(vec![root.clone()]);
        packages.add("my_hand", PathBuf::from("/elsewhere"));
        assert_eq!(
            packages.resolve("package://my_hand/m.stl").unwrap(),
            PathBuf::from("/elsewhere/m.stl")
        );
        assert_eq!(
            packages.resolve("package://my_hand//meshes/m.stl").unwrap(),
            PathBuf::from("/elsewhere/meshes/m.stl")
        );
        for bad in [
            "package://",
            "package://my_hand",
            "package:///m.stl",
            "package://my_hand/",
        ] {
            assert!(packages.resolve(bad).is_err(), "{bad}");
        }
    }
}
