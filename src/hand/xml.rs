//! An MJCF file as one element tree with its `<include>`s expanded, each element remembering
//! its file and line; built without recursion on the element depth and within a budget.
//!
//! Hostile input cannot exhaust the stack, the memory or the time: the tree is an arena walked
//! with explicit stacks (20,000 nested bodies load as well as 20); each file is read through the
//! size-limited reader; the whole expansion may read at most [`MAX_MJCF_BYTES`] and hold at most
//! [`MAX_ELEMENTS`] elements, however the includes fan out; a file may be included once only
//! (as in MuJoCo), which also ends include cycles; includes nest at most
//! [`MAX_INCLUDE_DEPTH`] deep; and line numbers come from a line index made once per file.

use super::HandError;
use crate::format::{read_text, LineIndex};
use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Largest total of MJCF text read for one model, over the main file and every include
/// (MuJoCo Menagerie's and MyoSuite's hands are well under 1 MB).
pub const MAX_MJCF_BYTES: u64 = 32 * 1024 * 1024;

/// Most elements in one model's expanded tree.
pub const MAX_ELEMENTS: usize = 1_000_000;

/// Deepest `<include>` nesting.
pub const MAX_INCLUDE_DEPTH: usize = 16;

/// An element: its tag, attributes, children (indices into the tree) and origin.
#[derive(Debug, Clone)]
pub struct Node {
    /// The tag.
    pub tag: String,
    /// Attributes in document order.
    pub attributes: Vec<(String, String)>,
    /// Child elements, indices into [`Tree::nodes`], in document order.
    pub children: Vec<usize>,
    /// The file it is written in.
    pub file: Arc<Path>,
    /// Its 1-based line.
    pub line: u32,
}

impl Node {
    /// The value of an attribute.
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// An error about this element, naming its file and line.
    pub fn error(&self, message: impl Into<String>) -> HandError {
        HandError::Element {
            path: self.file.display().to_string(),
            line: self.line,
            element: self.tag.clone(),
            message: message.into(),
        }
    }
}

/// The expanded tree: node 0 is the root element, the others in document order.
#[derive(Debug)]
pub struct Tree {
    /// Every element.
    pub nodes: Vec<Node>,
}

impl Tree {
    /// The root element.
    pub fn root(&self) -> &Node {
        &self.nodes[0]
    }

    /// The children of an element.
    pub fn children<'a>(&'a self, node: &'a Node) -> impl Iterator<Item = &'a Node> + 'a {
        node.children.iter().map(|&c| &self.nodes[c])
    }
}

/// What an expansion may still read.
struct Budget {
    bytes: u64,
    included: HashSet<PathBuf>,
}

/// Reads `path` (whose text is `text`, already read) and every file it includes into one tree.
/// The root element's tag is not checked here.
pub fn expand(path: &Path, text: &str) -> Result<Tree, HandError> {
    let mut tree = Tree { nodes: Vec::new() };
    let mut budget = Budget {
        bytes: MAX_MJCF_BYTES.saturating_sub(text.len() as u64),
        included: HashSet::from([canonical(path)]),
    };
    let file: Arc<Path> = Arc::from(path);
    let doc = parse(path, text)?;
    let lines = LineIndex::new(text);
    let root = doc.root_element();
    tree.nodes.push(element(&root, &file, &lines));
    add_children(&mut tree, &mut budget, &file, &lines, root, 0, 0)?;
    Ok(tree)
}

/// The canonical form of a path, to recognise a file included twice.
fn canonical(path: &Path) -> PathBuf {
    path.canonicalize().unwrap_or_else(|_| path.to_path_buf())
}

fn parse<'a>(path: &Path, text: &'a str) -> Result<roxmltree::Document<'a>, HandError> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: false,
        // Elements, and the text and comment nodes between them.
        nodes_limit: u32::try_from(4 * MAX_ELEMENTS).unwrap_or(u32::MAX),
        ..Default::default()
    };
    roxmltree::Document::parse_with_options(text, options).map_err(|e| HandError::Xml {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

fn element(e: &roxmltree::Node, file: &Arc<Path>, lines: &LineIndex) -> Node {
    Node {
        tag: e.tag_name().name().to_string(),
        attributes: e
            .attributes()
            .map(|a| (a.name().to_string(), a.value().to_string()))
            .collect(),
        children: Vec::new(),
        file: file.clone(),
        line: u32::try_from(lines.line(e.range().start)).unwrap_or(u32::MAX),
    }
}

/// Appends the element children of `first` (a document's element) under tree node `parent`,
/// depth first with an explicit stack; `<include>` elements are replaced by the included file's
/// top-level children. `depth` is the include nesting (bounded by [`MAX_INCLUDE_DEPTH`], the
/// only recursion here).
fn add_children(
    tree: &mut Tree,
    budget: &mut Budget,
    file: &Arc<Path>,
    lines: &LineIndex,
    first: roxmltree::Node,
    parent: usize,
    depth: usize,
) -> Result<(), HandError> {
    let mut stack: Vec<(roxmltree::Node, usize)> = first
        .children()
        .filter(roxmltree::Node::is_element)
        .map(|c| (c, parent))
        .collect();
    stack.reverse();
    while let Some((e, parent)) = stack.pop() {
        if tree.nodes.len() >= MAX_ELEMENTS {
            return Err(element(&e, file, lines).error(format!(
                "the model has more than {MAX_ELEMENTS} elements, the limit for one model"
            )));
        }
        let node = element(&e, file, lines);
        if node.tag == "include" {
            include(tree, budget, &node, parent, depth)?;
            continue;
        }
        let id = tree.nodes.len();
        tree.nodes.push(node);
        tree.nodes[parent].children.push(id);
        let start = stack.len();
        stack.extend(
            e.children()
                .filter(roxmltree::Node::is_element)
                .map(|c| (c, id)),
        );
        stack[start..].reverse();
    }
    Ok(())
}

/// Expands an `<include file>` element under tree node `parent`.
fn include(
    tree: &mut Tree,
    budget: &mut Budget,
    node: &Node,
    parent: usize,
    depth: usize,
) -> Result<(), HandError> {
    let name = node
        .attribute("file")
        .ok_or_else(|| node.error("needs a `file` attribute"))?;
    if depth >= MAX_INCLUDE_DEPTH {
        return Err(node.error(format!("includes nest more than {MAX_INCLUDE_DEPTH} deep")));
    }
    let target = node.file.parent().unwrap_or(Path::new(".")).join(name);
    if !budget.included.insert(canonical(&target)) {
        return Err(node.error(format!(
            "{} is already included: a file may be included once only",
            target.display()
        )));
    }
    let text = read_text(&target, budget.bytes, "the rest of the model's MJCF text").map_err(
        |e| match e {
            crate::format::ReadError::TooLarge { .. } => node.error(format!(
                "including {} makes the model's MJCF text larger than {MAX_MJCF_BYTES} bytes, the limit for one model",
                target.display()
            )),
            other => node.error(other.to_string()),
        },
    )?;
    budget.bytes -= text.len() as u64;
    let doc = parse(&target, &text)?;
    let file: Arc<Path> = Arc::from(target.as_path());
    let lines = LineIndex::new(&text);
    add_children(
        tree,
        budget,
        &file,
        &lines,
        doc.root_element(),
        parent,
        depth + 1,
    )
}
