//! Reading an element's attributes after its class defaults, every number checked by
//! [`crate::numbers`]: finite and within the bound of what it measures.

use super::super::xml::Node;
use super::super::HandError;
use super::defaults::Class;
use crate::numbers::{check, Quantity};

/// Longest excerpt of a malformed value quoted in a message.
const MAX_QUOTE: usize = 32;

/// The numbers of attribute `name` (value `value`) of `node`, each checked as `quantity`.
pub fn numbers(
    node: &Node,
    name: &str,
    value: &str,
    quantity: Quantity,
) -> Result<Vec<f64>, HandError> {
    value
        .split_ascii_whitespace()
        .map(|w| {
            let x = w.parse::<f64>().map_err(|_| {
                let quoted: String = w.chars().take(MAX_QUOTE).collect();
                node.error(format!("{name}: `{quoted}` is not a number"))
            })?;
            check(x, quantity).map_err(|reason| node.error(format!("{name}: {reason}")))
        })
        .collect()
}

/// An element's attributes: its own, else its class's.
pub struct Resolved<'a> {
    /// The element.
    pub node: &'a Node,
    /// Its class (none for bodies, which take no defaults).
    pub class: Option<&'a Class>,
}

impl Resolved<'_> {
    /// The attribute's value.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.node
            .attribute(name)
            .or_else(|| self.class.and_then(|c| c.get(&self.node.tag, name)))
    }

    /// The attribute's numbers, checked as `quantity`.
    pub fn numbers(&self, name: &str, quantity: Quantity) -> Result<Option<Vec<f64>>, HandError> {
        self.get(name)
            .map(|v| numbers(self.node, name, v, quantity))
            .transpose()
    }

    /// The attribute's first number (MuJoCo reads the first of `gear`, `coef`, ...).
    pub fn first(&self, name: &str, quantity: Quantity) -> Result<Option<f64>, HandError> {
        Ok(match self.numbers(name, quantity)? {
            Some(v) => Some(
                *v.first()
                    .ok_or_else(|| self.node.error(format!("{name} needs a number")))?,
            ),
            None => None,
        })
    }

    /// The attribute as exactly `N` numbers, checked as `quantity`.
    pub fn vector<const N: usize>(
        &self,
        name: &str,
        quantity: Quantity,
    ) -> Result<Option<[f64; N]>, HandError> {
        let Some(x) = self.numbers(name, quantity)? else {
            return Ok(None);
        };
        x.try_into().map(Some).map_err(|x: Vec<f64>| {
            self.node
                .error(format!("{name} needs {N} numbers, got {}", x.len()))
        })
    }
}
