//! `<default>` classes: nested, each inheriting its parent's attributes by element tag, with
//! its own written over them.
//!
//! A class stores only its own attributes and a link to its parent, so memory stays linear in
//! the file however many classes inherit how many attributes; look-ups walk the chain, which
//! nests at most [`MAX_DEFAULT_DEPTH`] deep.

use super::super::xml::{Node, Tree};
use super::super::HandError;
use std::collections::HashMap;
use std::sync::Arc;

/// Deepest nesting of `<default>` classes.
pub const MAX_DEFAULT_DEPTH: usize = 64;

/// One class: its own attributes by element tag, and its parent.
#[derive(Debug, Default)]
pub struct Class {
    own: HashMap<String, HashMap<String, String>>,
    parent: Option<Arc<Class>>,
}

impl Class {
    /// The value this class (or an ancestor) gives attribute `name` of elements `tag`.
    pub fn get(&self, tag: &str, name: &str) -> Option<&str> {
        let mut class = Some(self);
        while let Some(c) = class {
            if let Some(v) = c.own.get(tag).and_then(|a| a.get(name)) {
                return Some(v);
            }
            class = c.parent.as_deref();
        }
        None
    }
}

/// The classes of a model by name; `main` is the top-level `<default>` (present even when
/// the file has none).
pub type Classes = HashMap<String, Arc<Class>>;

/// Reads every top-level `<default>` element (and the classes nested in them) of `top`.
/// Top-level defaults all describe the `main` class (later attributes over earlier ones); a
/// repeated nested class name, a nested default without a `class` and nesting deeper than
/// [`MAX_DEFAULT_DEPTH`] are errors.
pub fn collect<'t>(tree: &'t Tree, top: &[&'t Node]) -> Result<Classes, HandError> {
    let sections: Vec<&Node> = top.iter().copied().filter(|n| n.tag == "default").collect();
    let main = Arc::new(own_attributes(tree, &sections, None));
    let mut classes = Classes::from([("main".to_string(), main.clone())]);
    let mut places: HashMap<String, String> = HashMap::new();
    // (element, parent class, depth), depth first.
    let mut stack: Vec<(&'t Node, Arc<Class>, usize)> = Vec::new();
    let push = |stack: &mut Vec<(&'t Node, Arc<Class>, usize)>,
                node: &'t Node,
                class: &Arc<Class>,
                depth: usize| {
        let nested: Vec<_> = tree.children(node).filter(|c| c.tag == "default").collect();
        stack.extend(nested.into_iter().rev().map(|c| (c, class.clone(), depth)));
    };
    for section in sections.iter().rev() {
        push(&mut stack, section, &main, 2);
    }
    while let Some((node, parent, depth)) = stack.pop() {
        if depth > MAX_DEFAULT_DEPTH {
            return Err(node.error(format!(
                "default classes nest more than {MAX_DEFAULT_DEPTH} deep"
            )));
        }
        let name = node
            .attribute("class")
            .ok_or_else(|| node.error("a nested default needs a `class`"))?;
        let place = format!("{}:{}", node.file.display(), node.line);
        if name == "main" {
            return Err(
                node.error("`main` is the top-level default class: name this one otherwise")
            );
        }
        if let Some(first) = places.insert(name.to_string(), place) {
            return Err(node.error(format!(
                "repeated default class `{name}` (the first is at {first}): class names must be unique"
            )));
        }
        let class = Arc::new(own_attributes(tree, &[node], Some(parent)));
        classes.insert(name.to_string(), class.clone());
        push(&mut stack, node, &class, depth + 1);
    }
    Ok(classes)
}

/// A class from the element children (other than nested defaults) of `sections`.
fn own_attributes(tree: &Tree, sections: &[&Node], parent: Option<Arc<Class>>) -> Class {
    let mut class = Class {
        own: HashMap::new(),
        parent,
    };
    for section in sections {
        for child in tree.children(section).filter(|c| c.tag != "default") {
            let entry = class.own.entry(child.tag.clone()).or_default();
            for (k, v) in &child.attributes {
                entry.insert(k.clone(), v.clone());
            }
        }
    }
    class
}
