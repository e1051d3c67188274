#!/usr/bin/env python3
"""Import circles between the modules (files) of each crate of the workspace.

For every crate (tt-symbolic, tt-jit, tt-description, tt-derive, tt-model, tt-app,
tt-cli, tt-py and the cross-checks' library tests/paper) this builds the graph
"module A uses module B" and prints every strongly connected component of more
than one module as a closed walk along real edges, one line each:

    tt-jit: cache -> native -> cache -> lower -> native ... (every arrow an edge)

It exits 1 if any crate checked has such a circle, 0 otherwise.

    .ci/import-cycles.py                  # every crate
    .ci/import-cycles.py --crate tt-jit   # one crate (directory name)
    .ci/import-cycles.py --edges          # also every edge of each circle, with file:line

What a module is
    The tree of `mod` declarations from each crate root (src/lib.rs, src/main.rs;
    tests/paper/lib.rs): src/a/b.rs or src/a/b/mod.rs is module `a::b`, an
    inline `mod x { ... }` block is a module of its own. The root is shown as
    `crate`; the modules of a binary root that also has a library are shown
    as `main.rs:name`. `#[path]` attributes are not followed (a warning says so).

What is an edge A -> B
    A path in A's source that names B or an item of B:
    * `use` declarations, whatever their visibility, braces expanded
      (`use crate::a::{self, b::C}`), starting with `crate`, `super`, `self`
      or the name of a module A declares;
    * paths in code: `crate::x::...`, `super::...`, `self::...`, `child::...`.
    `super` is the parent of the module the code is in (in src/a/b.rs that
    is `a`, in src/a/mod.rs the root). A path goes to the deepest module it
    names; an item name after it that the module merely imports or re-exports
    (`pub use other::Item`, or a plain `use`) is followed to the module that
    defines it, so `crate::Poly` (re-exported by lib.rs) is an edge to `poly`,
    not to the root, and `super::Line` in print/system.rs goes to
    print::equations. Glob imports (`use x::*`) go to x.

What does not count
    * An edge from a module to one of its own descendants made by its `mod`
      declaration or by a re-export of the descendant's items (`pub use`,
      `pub(crate) use`, ...): that is how a parent declares and exposes its
      children, not a dependency of the parent's code. Every other edge
      counts, in both directions: a child using an item *defined* in its
      parent (`super::Thing`) while the parent's own code uses the child
      (a plain `use child::X` or `child::f()` in the parent) is a circle.
    * Comments (doc comments and their intra-doc links included) and the
      contents of string and character literals.
    * Modules under `#[cfg(test)]` (inline `#[cfg(test)] mod tests { ... }` or
      a file `#[cfg(test)] mod tests;`) and everything in them: test code is a
      leaf that may use anything it checks, and nothing in the crate's own
      code depends on it.
    * Paths into other crates (`tt_symbolic::...`, `std::...`) and `$crate`
      in macros.

It is a reading of the source with regular expressions, not a compiler: it
can miss a path built by a macro, and a local name that happens to equal a
declared child module's name followed by `::` would count as that module.
Standard library only.
"""

import argparse
import os
import re
import sys
from collections import defaultdict, deque

CRATES = [
    "tt-symbolic",
    "tt-jit",
    "tt-description",
    "tt-derive",
    "tt-model",
    "tt-app",
    "tt-cli",
    "tt-py",
    "tests/paper",
]

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# --------------------------------------------------------------------------
# Lexing: comments and literals blanked (newlines kept, so lines still count)


def strip(src):
    """The source with comments and the contents of string and character
    literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(src)

    def blank(s):
        return "".join(c if c == "\n" else " " for c in s)

    while i < n:
        c = src[i]
        if src.startswith("//", i):
            j = src.find("\n", i)
            j = n if j < 0 else j
            out.append(blank(src[i:j]))
            i = j
        elif src.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if src.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif src.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append(blank(src[i:j]))
            i = j
        elif c in "rb" and (i == 0 or not (src[i - 1].isalnum() or src[i - 1] == "_")) and re.match(
            r'(?:br|r)#*"', src[i:i + 300]
        ):
            m = re.match(r'(?:br|r)(#*)"', src[i:])
            close = '"' + m.group(1)
            j = src.find(close, i + m.end())
            j = n if j < 0 else j + len(close)
            out.append(blank(src[i:j]))
            i = j
        elif c == '"' or (c == "b" and src.startswith('b"', i)
                          and (i == 0 or not (src[i - 1].isalnum() or src[i - 1] == "_"))):
            j = i + (2 if c == "b" else 1)
            while j < n and src[j] != '"':
                j += 2 if src[j] == "\\" else 1
            j = min(j + 1, n)
            out.append('"' + blank(src[i + 1:j - 1]) + '"')
            i = j
        elif c == "'":
            # a character literal ('x', '\n', '\u{1F600}') or a lifetime ('a)
            if i + 1 < n and src[i + 1] == "\\":
                j = src.find("'", i + 3)
                j = n if j < 0 else j + 1
                out.append(blank(src[i:j]))
                i = j
            elif i + 2 < n and src[i + 2] == "'":
                out.append("   ")
                i += 3
            else:
                out.append(c)
                i += 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def matching_brace(text, open_at):
    """The index just after the brace closing the one at `open_at`."""
    depth = 0
    for j in range(open_at, len(text)):
        if text[j] == "{":
            depth += 1
        elif text[j] == "}":
            depth -= 1
            if depth == 0:
                return j + 1
    return len(text)


def line_of(text, pos):
    return text.count("\n", 0, pos) + 1


# --------------------------------------------------------------------------
# The module tree

MOD_RE = re.compile(
    r"((?:#\s*!?\s*\[[^\]]*\]\s*)*)"  # attributes
    r"(?:pub(?:\s*\([^)]*\))?\s+)?mod\s+(?:r#)?(\w+)\s*([;{])"
)
CFG_TEST_RE = re.compile(r"#\s*\[\s*cfg\s*\(\s*test\s*\)\s*\]")


class Module:
    def __init__(self, path, file, text, offset, dir_for_children):
        self.path = path  # tuple of names from the root
        self.file = file
        self.text = text  # this module's own source (child blocks blanked)
        self.offset = offset  # where `text` starts in the stripped file
        self.file_text = None  # the whole stripped file (for line numbers)
        self.dir = dir_for_children
        self.children = {}  # name -> Module (not cfg(test))
        self.imports = {}  # name -> (absolute path tuple, is_reexport)
        self.globs = []
        self.uses = []  # (absolute path tuple, line, is_reexport, text)


class Crate:
    def __init__(self, name, root_dir):
        self.name = name
        self.root_dir = root_dir
        self.trees = []  # (label prefix, root Module)
        self.warnings = []

    def load(self):
        for root_file, prefix in (("lib.rs", ""), ("main.rs", "main.rs:")):
            f = os.path.join(self.root_dir, root_file)
            if os.path.exists(f):
                self.trees.append((prefix, self.load_file((), f, os.path.dirname(f))))
        if len(self.trees) == 1:
            self.trees = [("", self.trees[0][1])]

    def load_file(self, path, file, child_dir):
        with open(file, encoding="utf-8") as fh:
            text = strip(fh.read())
        m = self.load_text(path, file, text, 0, child_dir)
        return m

    def load_text(self, path, file, text, offset, child_dir, file_text=None):
        """The module `path` whose source is `text` (a file or the inside of
        an inline `mod x { ... }`)."""
        module = Module(path, file, None, offset, child_dir)
        module.file_text = file_text if file_text is not None else text
        own = list(text)
        pos = 0
        while True:
            m = MOD_RE.search(text, pos)
            if not m:
                break
            attrs, name, kind = m.group(1), m.group(2), m.group(3)
            if "path" in attrs and re.search(r"\bpath\s*=", attrs):
                self.warnings.append(f"{file}:{line_of(module.file_text, offset + m.start())}: "
                                     "#[path] not followed")
            is_test = bool(CFG_TEST_RE.search(attrs))
            if kind == "{":
                end = matching_brace(text, m.end() - 1)
                if not is_test:
                    child = self.load_text(path + (name,), file, text[m.end():end - 1],
                                           offset + m.end(), os.path.join(child_dir, name),
                                           module.file_text)
                    module.children[name] = child
                for j in range(m.start(), end):
                    if own[j] != "\n":
                        own[j] = " "
                pos = end
            else:
                if not is_test:
                    candidates = [os.path.join(child_dir, name + ".rs"),
                                  os.path.join(child_dir, name, "mod.rs")]
                    found = [c for c in candidates if os.path.exists(c)]
                    if found:
                        f = found[0]
                        sub_dir = (os.path.dirname(f) if f.endswith("mod.rs")
                                   else os.path.join(child_dir, name))
                        module.children[name] = self.load_file(path + (name,), f, sub_dir)
                    else:
                        self.warnings.append(f"{file}: no file for `mod {name};`")
                for j in range(m.start(), m.end()):
                    own[j] = " "
                pos = m.end()
        module.text = "".join(own)
        return module


# --------------------------------------------------------------------------
# Paths

USE_RE = re.compile(r"(?<![\w$])((?:pub(?:\s*\([^)]*\))?\s+)?)use\s+(?!<)([^;]*);")
PUB_IN_RE = re.compile(r"pub\s*\(\s*in\s+[^)]*\)")
IDENT = r"(?:r#)?[A-Za-z_]\w*"


def split_top(s):
    """`a, b::{c, d}, e` split at the commas outside braces."""
    parts, depth, cur = [], 0, []
    for ch in s:
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    parts.append("".join(cur))
    return [p.strip() for p in parts if p.strip()]


def expand_use(tree, prefix=()):
    """The leaves of a use tree: (segments, alias or None, is_glob)."""
    tree = tree.strip()
    if tree.startswith("::"):
        tree = tree[2:].strip()
    if tree.startswith("{") and tree.endswith("}"):
        out = []
        for part in split_top(tree[1:-1]):
            out.extend(expand_use(part, prefix))
        return out
    brace = tree.find("{")
    if brace >= 0:
        head = [s.strip() for s in tree[:brace].split("::") if s.strip()]
        return expand_use(tree[brace:], prefix + tuple(head))
    alias = None
    m = re.match(r"(.*?)\s+as\s+(\w+)$", tree, re.S)
    if m:
        tree, alias = m.group(1), m.group(2)
    segs = [s.strip().replace("r#", "") for s in tree.split("::") if s.strip()]
    if segs == ["*"]:
        return [(prefix, None, True)]
    if segs and segs[-1] == "*":
        return [(prefix + tuple(segs[:-1]), None, True)]
    if segs == ["self"]:
        return [(prefix, alias, False)]
    return [(prefix + tuple(segs), alias, False)]


def anchor(module, segs, tree_root):
    """`segs` (as written in `module`) as a path from the crate root, or None
    when it is a path into another crate."""
    if not segs:
        return None
    first = segs[0]
    if first == "crate":
        return tuple(segs[1:])
    base = list(module.path)
    i = 0
    if first in ("self", "super"):
        while i < len(segs) and segs[i] in ("self", "super"):
            if segs[i] == "super":
                if not base:
                    return None
                base.pop()
            i += 1
        return tuple(base) + tuple(segs[i:])
    if first in module.children:
        return tuple(module.path) + tuple(segs)
    return None


def find(tree_root, path):
    node = tree_root
    for name in path:
        node = node.children.get(name)
        if node is None:
            return None
    return node


def resolve(tree_root, path, seen=None):
    """The module that `path` (from the root) names or whose item it names,
    following imports and re-exports of the item's name."""
    seen = seen or set()
    node, depth = tree_root, 0
    for name in path:
        child = node.children.get(name)
        if child is None:
            break
        node, depth = child, depth + 1
    if depth < len(path):
        item = path[depth]
        key = (node.path, item)
        if item in node.imports and key not in seen:
            seen.add(key)
            target = resolve(tree_root, node.imports[item][0] + tuple(path[depth + 1:]), seen)
            if target is not None:
                return target
    return node


INLINE_RE = re.compile(r"(?<![\w$:.])(crate|super|self)((?:\s*::\s*(?:r#)?\w+)+)")


def collect(crate, tree_root, module):
    text = PUB_IN_RE.sub(lambda m: " " * len(m.group(0)), module.text)
    body = list(text)
    for m in USE_RE.finditer(text):
        reexport = bool(m.group(1).strip())
        line = line_of(module.file_text, module.offset + m.start())
        for segs, alias, glob in expand_use(m.group(2)):
            absolute = anchor(module, list(segs), tree_root)
            if absolute is None:
                continue
            snippet = "use " + "::".join(segs) + ("::*" if glob else "")
            module.uses.append((absolute, line, reexport, snippet))
            if glob:
                module.globs.append(absolute)
            elif absolute:
                name = alias or absolute[-1]
                module.imports[name] = (absolute, reexport)
        for j in range(m.start(), m.end()):
            if body[j] != "\n":
                body[j] = " "
    body = "".join(body)
    for m in INLINE_RE.finditer(body):
        segs = [m.group(1)] + [s.strip().replace("r#", "") for s in m.group(2).split("::") if s.strip()]
        absolute = anchor(module, segs, tree_root)
        if absolute is not None:
            module.uses.append((absolute, line_of(module.file_text, module.offset + m.start()),
                                False, "::".join(segs)))
    if module.children:
        names = "|".join(re.escape(n) for n in module.children)
        for m in re.finditer(r"(?<![\w$:.])(" + names + r")\s*::\s*(\w+)", body):
            segs = [m.group(1), m.group(2)]
            module.uses.append((tuple(module.path) + tuple(segs),
                                line_of(module.file_text, module.offset + m.start()), False,
                                "::".join(segs)))
    for child in module.children.values():
        collect(crate, tree_root, child)


def all_modules(module):
    yield module
    for child in module.children.values():
        yield from all_modules(child)


def graph(crate, prefix, tree_root):
    """name -> {name: [evidence]} over the modules of one tree."""
    collect(crate, tree_root, tree_root)

    def label(path):
        return prefix + ("::".join(path) if path else "crate")

    edges = defaultdict(lambda: defaultdict(list))
    nodes = []
    for module in all_modules(tree_root):
        a = label(module.path)
        nodes.append(a)
        for absolute, line, reexport, snippet in module.uses:
            target = resolve(tree_root, absolute)
            if target is None or target is module:
                continue
            descendant = target.path[:len(module.path)] == module.path
            if descendant and reexport:
                continue  # the parent exposing its child
            where = os.path.relpath(module.file, ROOT)
            edges[a][label(target.path)].append(f"{where}:{line}: {snippet}")
    return nodes, edges


# --------------------------------------------------------------------------
# Strongly connected components and a closed walk through each


def sccs(nodes, edges):
    index, low, on, stack, out = {}, {}, set(), [], []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, {})):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return [c for c in out if len(c) > 1]


def shortest(edges, comp, a, b):
    prev, queue = {a: None}, deque([a])
    while queue:
        v = queue.popleft()
        if v == b:
            break
        for w in sorted(edges.get(v, {})):
            if w in comp and w not in prev:
                prev[w] = v
                queue.append(w)
    path, v = [], b
    while v is not None:
        path.append(v)
        v = prev[v]
    return path[::-1]


def walk(edges, comp):
    """A closed walk from the first module through every module of `comp`."""
    comp_set = set(comp)
    start = comp[0]
    route, here, todo = [start], start, [c for c in comp[1:]]
    while todo:
        nxt = todo.pop(0)
        if nxt in route:
            continue
        route += shortest(edges, comp_set, here, nxt)[1:]
        here = nxt
    route += shortest(edges, comp_set, here, start)[1:]
    return route


# --------------------------------------------------------------------------


def check(name, show_edges):
    root_dir = os.path.join(ROOT, name) if name == "tests/paper" else os.path.join(ROOT, name, "src")
    crate = Crate(name, root_dir)
    crate.load()
    found = 0
    for warning in crate.warnings:
        print(f"{name}: warning: {warning}", file=sys.stderr)
    for prefix, tree_root in crate.trees:
        nodes, edges = graph(crate, prefix, tree_root)
        for comp in sccs(nodes, edges):
            found += 1
            print(f"{name}: " + " -> ".join(walk(edges, comp)))
            if show_edges:
                for a in comp:
                    for b in sorted(edges[a]):
                        if b in comp:
                            for ev in edges[a][b]:
                                print(f"    {a} -> {b}    {ev}")
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--crate", action="append",
                        help="check only this crate (directory name, e.g. tt-jit or tests/paper); repeatable")
    parser.add_argument("--edges", action="store_true",
                        help="print the edges inside each circle and where they come from")
    args = parser.parse_args()
    names = CRATES
    if args.crate:
        names = []
        for wanted in args.crate:
            match = [c for c in CRATES if c == wanted.rstrip("/") or os.path.basename(c) == wanted]
            if not match:
                parser.error(f"unknown crate {wanted!r} (one of: {', '.join(CRATES)})")
            names += match
    total = sum(check(name, args.edges) for name in names)
    if total == 0:
        print(f"no import circles in {', '.join(names)}")
    return 1 if total else 0


if __name__ == "__main__":
    sys.exit(main())
