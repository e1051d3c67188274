//! The engine's derivation of each built-in body, as `#[derive(ContactBody)]`
//! runs it at compile time: `tt_description::derive` (the description's
//! expressions converted, checked, the Newton-Euler equations derived and
//! solved, the declared quantities proven, the vector form derived).
//!
//! The descriptions are the `#[body(...)]` attributes of
//! `tt-model/src/bodies.rs` itself, read with syn outside the timed loop, so
//! that the bench derives exactly what the macro derives. Run with
//! `cargo bench -p tt-benches --bench derivation`, optimised; the
//! figures, optimised and at opt-level 0, are in docs/benchmarks.md.

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use syn::{Attribute, Fields, Ident, Item};
use tt_description::AttrEntry;

/// The file the built-in bodies are declared in.
const BODIES: &str = include_str!("../tt-model/src/bodies.rs");

/// A struct of `bodies.rs` with its `#[body(...)]` attribute.
struct BuiltIn {
    name: Ident,
    fields: Vec<Ident>,
    attr: Attribute,
    entries: Vec<AttrEntry>,
}

/// Every struct of `bodies.rs` that has a `#[body(...)]` attribute.
fn built_in_bodies() -> Vec<BuiltIn> {
    let file = syn::parse_file(BODIES).expect("bodies.rs parses");
    file.items
        .into_iter()
        .filter_map(|item| match item {
            Item::Struct(s) => Some(s),
            _ => None,
        })
        .filter_map(|s| {
            let attr = s.attrs.iter().find(|a| a.path().is_ident("body"))?.clone();
            let Fields::Named(named) = &s.fields else {
                return None;
            };
            let fields = named.named.iter().filter_map(|f| f.ident.clone()).collect();
            let entries = tt_description::attr_entries(&attr).expect("entries parse");
            Some(BuiltIn {
                name: s.ident,
                fields,
                attr,
                entries,
            })
        })
        .collect()
}

fn derivation(c: &mut Criterion) {
    let bodies = built_in_bodies();
    assert_eq!(bodies.len(), 7, "the seven built-in bodies");
    let mut group = c.benchmark_group("derivation");
    group.sample_size(10);
    for body in &bodies {
        let name = body.name.to_string();
        let fields: Vec<&Ident> = body.fields.iter().collect();
        group.bench_function(&name, |b| {
            b.iter(|| {
                let derived = tt_description::derive(&name, &fields, &body.entries, &body.attr)
                    .expect("derives");
                black_box(derived)
            })
        });
    }
    group.finish();
}

criterion_group!(benches, derivation);
criterion_main!(benches);
