//! A selector: an Integer variable whose values, numbered from 1, choose
//! one of a list, the list written into the variable's description
//! (`reference trajectory: 1 circle, 2 sinusoid, ...`) and a value outside
//! it refused naming them.
//!
//! Selectors are declared as FMI Integers with `min` and `max`, not as
//! Enumerations: libcosim and Ecos ignore Enumeration variables, so a value
//! set through them would be silently dropped.

use std::fmt::Write;

use super::check;
use super::error::FmuError;
use super::xml::escape;

/// One value of a selector: (name, value, description).
pub type Item = (&'static str, i32, &'static str);

/// The values a selector variable takes, numbered from 1.
#[derive(Debug, PartialEq, Eq)]
pub struct Choices {
    /// What the values choose, as the variable's description begins.
    pub what: &'static str,
    /// Items, numbered from 1.
    pub items: &'static [Item],
}

impl Choices {
    /// Largest value (the smallest is 1).
    pub const fn max(&self) -> i32 {
        self.items.len() as i32
    }

    /// The item with value `k`, if any.
    pub fn item(&self, k: i32) -> Option<&'static Item> {
        self.items.iter().find(|&&(_, value, _)| value == k)
    }

    /// The values with their names: `1 circle, 2 sinusoid, ...`.
    pub fn listing(&self) -> String {
        let items: Vec<String> = self
            .items
            .iter()
            .map(|(name, value, _)| format!("{value} {name}"))
            .collect();
        items.join(", ")
    }

    /// The variable's description: what it chooses, then the values.
    pub fn description(&self) -> String {
        format!("{}: {}", self.what, self.listing())
    }

    /// The values of the selector `var` as an HTML list, for an FMU's
    /// documentation.
    pub fn html(&self, out: &mut String, var: &str) {
        let _ = writeln!(
            out,
            "<p><code>{var}</code> ({}):</p>\n<ul>",
            escape(self.what)
        );
        for (name, value, d) in self.items {
            let _ = writeln!(out, "<li>{value} <code>{name}</code>: {}</li>", escape(d));
        }
        out.push_str("</ul>\n");
    }

    /// `k` for the selector `name` if it is one of the values, else its
    /// refusal naming them ([`check::choice_refused`]).
    pub fn check(&self, name: &str, k: i32) -> Result<(), FmuError> {
        match self.item(k) {
            Some(_) => Ok(()),
            None => Err(check::choice_refused(name, k, self.max(), &self.listing())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FRUIT: Choices = Choices {
        what: "fruit",
        items: &[("apple", 1, "red"), ("pear", 2, "green")],
    };

    #[test]
    fn values_listed_and_others_refused() {
        assert_eq!(FRUIT.description(), "fruit: 1 apple, 2 pear");
        assert_eq!(FRUIT.max(), 2);
        assert!(FRUIT.check("f", 2).is_ok());
        assert_eq!(
            FRUIT.check("f", 0).unwrap_err().message,
            "f = 0 refused: not one of 1..2 (1 apple, 2 pear)"
        );
    }
}
