//! Names and lists that live as long as the program, each made once: the
//! `&'static` names of bodies derived at run time ([`crate::interpreted`]),
//! which [`crate::ContactBody`]'s and [`crate::simulate::Dynamics`]' names
//! are. A second body made from the same description (a run per parameter
//! value, a loop in a notebook) reuses the first one's, so the memory they
//! take is bounded by the distinct descriptions, not by the bodies made.

use std::any::{Any, TypeId};
use std::collections::{HashMap, HashSet};
use std::hash::Hash;
use std::sync::{Mutex, OnceLock};

/// The names made so far.
fn names() -> &'static Mutex<HashSet<&'static str>> {
    static NAMES: OnceLock<Mutex<HashSet<&'static str>>> = OnceLock::new();
    NAMES.get_or_init(|| Mutex::new(HashSet::new()))
}

/// The lists made so far, a set of `&'static [T]` per type `T`.
fn lists() -> &'static Mutex<HashMap<TypeId, Box<dyn Any + Send>>> {
    static LISTS: OnceLock<Mutex<HashMap<TypeId, Box<dyn Any + Send>>>> = OnceLock::new();
    LISTS.get_or_init(|| Mutex::new(HashMap::new()))
}

/// `text` as a `&'static str`: the same one for equal texts.
///
/// ```
/// let a = tt_model::interned::name(&String::from("omega3"));
/// let b = tt_model::interned::name("omega3");
/// assert!(std::ptr::eq(a, b));
/// ```
pub fn name(text: &str) -> &'static str {
    let mut made = names().lock().unwrap_or_else(|e| e.into_inner());
    if let Some(found) = made.get(text) {
        return found;
    }
    let leaked: &'static str = Box::leak(text.to_string().into_boxed_str());
    made.insert(leaked);
    leaked
}

/// `items` as a `&'static [T]`: the same one for equal lists.
///
/// ```
/// let a = tt_model::interned::list(vec!["theta", "omega3"]);
/// let b = tt_model::interned::list(vec!["theta", "omega3"]);
/// assert!(std::ptr::eq(a, b));
/// assert_eq!(a, ["theta", "omega3"]);
/// ```
pub fn list<T: Hash + Eq + Send + Sync + 'static>(items: Vec<T>) -> &'static [T] {
    let mut made = lists().lock().unwrap_or_else(|e| e.into_inner());
    let set = made
        .entry(TypeId::of::<T>())
        .or_insert_with(|| Box::new(HashSet::<&'static [T]>::new()));
    let Some(set) = set.downcast_mut::<HashSet<&'static [T]>>() else {
        // a set is stored under its own type's id: not reached
        return Box::leak(items.into_boxed_slice());
    };
    if let Some(found) = set.get(items.as_slice()) {
        return found;
    }
    let leaked: &'static [T] = Box::leak(items.into_boxed_slice());
    set.insert(leaked);
    leaked
}
