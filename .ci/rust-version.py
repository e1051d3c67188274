#!/usr/bin/env python3
"""The workspace's declared rust-version against what the lock file needs.

Reads `cargo metadata` (the locked dependency graph) and fails (exit 1)
when a package in it declares a `rust-version` newer than the workspace's,
naming the packages; the declared version is then wrong and must be raised
(or the dependency held back). Exit 0 prints the declared version and the
newest that any dependency needs. Only one toolchain is installed here, so
the declared version is checked against the dependencies' declarations
rather than by building with that toolchain.
"""
import json
import subprocess
import sys


def version(text):
    """`1.85` and `1.85.0` alike, as (major, minor, patch)."""
    parts = [int(part) for part in text.split(".")]
    return tuple(parts + [0] * (3 - len(parts)))


def main():
    metadata = json.loads(
        subprocess.run(
            ["cargo", "metadata", "--format-version", "1", "--locked"],
            check=True,
            capture_output=True,
            text=True,
        ).stdout
    )
    members = set(metadata["workspace_members"])
    packages = metadata["packages"]
    declared = {
        p["rust_version"] for p in packages if p["id"] in members and p.get("rust_version")
    }
    if len(declared) != 1:
        print(f"the workspace's packages declare rust-version {sorted(declared)}: expected one")
        return 1
    (ours,) = declared
    needs = [
        (version(p["rust_version"]), f"{p['name']} {p['version']}")
        for p in packages
        if p["id"] not in members and p.get("rust_version")
    ]
    newest = max(needs, default=((0,), "nothing"))
    newer = sorted(name for v, name in needs if v > version(ours))
    if newer:
        print(f"rust-version {ours} is older than what these dependencies need:")
        for v, name in sorted(needs, reverse=True):
            if v > version(ours):
                print(f"  {name}: {'.'.join(map(str, v[:2]))}")
        return 1
    print(f"rust-version {ours}; the newest any dependency needs: "
          f"{'.'.join(map(str, newest[0][:2]))} ({newest[1]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
