//! What the loader checks on a URDF's XML before urdf-rs reads it: the root element, the
//! nesting depth (urdf-rs recurses on it), and the line of each link and joint for messages,
//! found once by name.

use super::super::HandError;
use crate::format::LineIndex;
use std::collections::HashMap;
use std::path::Path;

/// Deepest element nesting of a URDF (a valid one nests 5 deep: robot, link, collision,
/// geometry, box).
pub const MAX_URDF_DEPTH: usize = 32;

/// The lines of a URDF's `<link>` and `<joint>` elements, by tag and name.
#[derive(Debug, Default)]
pub struct Outline {
    lines: HashMap<(String, String), u32>,
}

impl Outline {
    /// Checks the XML of `text` and indexes its links and joints.
    pub fn read(path: &Path, text: &str) -> Result<Self, HandError> {
        let xml = |message: String| HandError::Xml {
            path: path.display().to_string(),
            message,
        };
        let doc = roxmltree::Document::parse_with_options(
            text,
            roxmltree::ParsingOptions {
                allow_dtd: false,
                nodes_limit: u32::MAX,
                ..Default::default()
            },
        )
        .map_err(|e| xml(e.to_string()))?;
        let root = doc.root_element();
        if root.tag_name().name() != "robot" {
            return Err(xml(format!(
                "the root element is <{}>: a URDF file's root element is <robot>",
                root.tag_name().name()
            )));
        }
        let index = LineIndex::new(text);
        let mut stack = vec![(root, 1usize)];
        while let Some((node, depth)) = stack.pop() {
            if depth > MAX_URDF_DEPTH {
                return Err(xml(format!(
                    "line {}: elements nest more than {MAX_URDF_DEPTH} deep",
                    index.line(node.range().start)
                )));
            }
            stack.extend(
                node.children()
                    .filter(roxmltree::Node::is_element)
                    .map(|c| (c, depth + 1)),
            );
        }
        let mut outline = Outline::default();
        for e in root.children().filter(roxmltree::Node::is_element) {
            let tag = e.tag_name().name();
            if let (true, Some(name)) = (tag == "link" || tag == "joint", e.attribute("name")) {
                let line = u32::try_from(index.line(e.range().start)).unwrap_or(u32::MAX);
                outline
                    .lines
                    .entry((tag.to_string(), name.to_string()))
                    .or_insert(line);
            }
        }
        Ok(outline)
    }

    /// The 1-based line of the first `<tag name="name">` (0 when there is none).
    pub fn line(&self, tag: &str, name: &str) -> u32 {
        self.lines
            .get(&(tag.to_string(), name.to_string()))
            .copied()
            .unwrap_or(0)
    }
}
