//! Unique element names: MuJoCo's compiler rejects a repeated body, joint, site, geom, tendon,
//! actuator or mesh name, and so does the loader; the same maps answer look-ups by name in
//! constant time.

use super::super::xml::Node;
use super::super::HandError;
use std::collections::HashMap;

/// The names of one kind of element, each with its index and where it was first written.
#[derive(Debug, Default)]
pub struct Names {
    by_name: HashMap<String, (usize, String)>,
}

impl Names {
    /// Records `node`'s `name` attribute (if any) for `index`; a name already taken is an
    /// error naming both places. `kind` names the element kind in the message ("body").
    pub fn add(&mut self, node: &Node, index: usize, kind: &str) -> Result<(), HandError> {
        let Some(name) = node.attribute("name") else {
            return Ok(());
        };
        let place = format!("{}:{}", node.file.display(), node.line);
        if let Some((_, first)) = self.by_name.get(name) {
            return Err(node.error(format!(
                "repeated {kind} name `{name}` (the first is at {first}): names must be unique"
            )));
        }
        self.by_name.insert(name.to_string(), (index, place));
        Ok(())
    }

    /// The index of a name.
    pub fn get(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).map(|(i, _)| *i)
    }
}
