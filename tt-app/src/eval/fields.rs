//! The members of a JSON object, read so that a key given twice is noticed.
//!
//! serde_json's own maps keep the last of two equal keys without a word; a
//! line that gives `"theta"` twice would be evaluated at one of them. This
//! map keeps the first and remembers the repeated key, which the reader then
//! reports as an error.

use std::collections::btree_map::{self, BTreeMap, Entry};
use std::fmt;

use serde::de::{Deserialize, Deserializer, MapAccess, Visitor};
use serde_json::value::RawValue;

/// The members of a JSON object, each value kept as its JSON text, and the
/// first key that came a second time (keys compare after unescaping, so
/// `"m"` and `"\u006d"` are the same key).
#[derive(Debug, Clone, Default)]
pub(super) struct Fields {
    /// The members, each with the value of its first occurrence.
    members: BTreeMap<String, Box<RawValue>>,
    /// The first key met again, if any.
    duplicate: Option<String>,
}

impl Fields {
    /// The JSON text of the member `key`.
    pub(super) fn get(&self, key: &str) -> Option<&RawValue> {
        self.members.get(key).map(|raw| &**raw)
    }

    /// The keys, in sorted order, each once.
    pub(super) fn keys(&self) -> btree_map::Keys<'_, String, Box<RawValue>> {
        self.members.keys()
    }

    /// The first key that the object gave twice, if it did.
    pub(super) fn duplicate(&self) -> Option<&str> {
        self.duplicate.as_deref()
    }
}

impl<'de> Deserialize<'de> for Fields {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(FieldsVisitor)
    }
}

/// Builds [`Fields`] from a JSON object.
struct FieldsVisitor;

impl<'de> Visitor<'de> for FieldsVisitor {
    type Value = Fields;

    fn expecting(&self, formatter: &mut fmt::Formatter) -> fmt::Result {
        formatter.write_str("a JSON object")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Fields, A::Error> {
        let mut fields = Fields::default();
        while let Some(key) = map.next_key::<String>()? {
            let value: Box<RawValue> = map.next_value()?;
            match fields.members.entry(key) {
                Entry::Vacant(slot) => {
                    slot.insert(value);
                }
                Entry::Occupied(slot) => {
                    if fields.duplicate.is_none() {
                        fields.duplicate = Some(slot.key().clone());
                    }
                }
            }
        }
        Ok(fields)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Fields {
        serde_json::from_str(text).expect("an object")
    }

    #[test]
    fn distinct_keys() {
        let fields = read(r#"{"b": [1, 2], "a": 1}"#);
        assert_eq!(fields.keys().collect::<Vec<_>>(), ["a", "b"]);
        assert_eq!(fields.get("b").map(RawValue::get), Some("[1, 2]"));
        assert_eq!(fields.duplicate(), None);
    }

    #[test]
    fn the_first_repeated_key_is_kept() {
        let fields = read(r#"{"a": 1, "b": 2, "b": 3, "a": 4}"#);
        assert_eq!(fields.duplicate(), Some("b"));
        assert_eq!(fields.get("a").map(RawValue::get), Some("1"));
        assert_eq!(fields.get("b").map(RawValue::get), Some("2"));
    }

    #[test]
    fn keys_compare_unescaped() {
        assert_eq!(read(r#"{"m": 1, "\u006d": 2}"#).duplicate(), Some("m"));
    }

    #[test]
    fn nested_objects_are_not_looked_into() {
        assert_eq!(read(r#"{"a": {"x": 1, "x": 2}}"#).duplicate(), None);
    }

    #[test]
    fn not_an_object_is_an_error() {
        assert!(serde_json::from_str::<Fields>("[1]").is_err());
        assert!(serde_json::from_str::<Fields>(r#"{"a": }"#).is_err());
    }
}
