"""Structure guard: keeps the house's floors as ARCHITECTURE.md draws them.

Three rules, checked over every source file below the root (build outputs
and installed packages left out):

1. No file-level import cycle inside a Rust crate. File A depends on file B
   when A names a path into B's module (``use crate::x::y``, ``super::z``,
   ``self::child::Item``, a child module's name followed by ``::``), the
   bare ``mod b;`` declaration excepted. A path that stops at a module
   because the next segment is an item re-exported there depends on the
   re-exporting file. Test code (``#[cfg(test)]`` items and files declared
   as ``#[cfg(test)] mod x;``) is left out.
2. No Rust, Python or JavaScript source file has more than ``MAX_LINES``
   non-blank lines outside its tests (Rust ``#[cfg(test)]`` items, files
   declared as test modules, and any file under a ``tests/`` folder are not
   counted).
3. Every crate says ``#![forbid(unsafe_code)]`` at its roots, but those
   of ``UNSAFE_ALLOWED``, which need unsafe code and say why.

Run ``python -m auvtools.guard [ROOT]``; it prints each violation and exits
with status 1 if there is any, 0 otherwise.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

#: Largest number of non-blank lines a source file may have outside its tests.
MAX_LINES = 500

#: The crates that may use unsafe code, with the reason; every other crate
#: root must say ``#![forbid(unsafe_code)]``.
UNSAFE_ALLOWED = {
    "fmu/fmi": "the C ABI of the FMI standard: exported functions take raw pointers",
}

#: Folders never searched: build outputs, installed packages, VCS data.
SKIP_DIRS = {".git", "target", "node_modules", ".venv", "dist", "__pycache__", "pkg"}

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


# ----------------------------------------------------------------------------
# Rust lexing: comments and literals out, tokens in.


def _strip_rust(text: str) -> str:
    """Blank out comments, string and char literals, keeping line breaks."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif (m := re.match(r'b?r(#*)"', text[i : i + 300])) and (
            i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")
        ):
            close = '"' + m.group(1)
            j = text.find(close, i + m.end())
            j = n if j < 0 else j + len(close)
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2 : j]))
            i = j
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2 : j]))
            i = j
        elif c == "'":
            if i + 1 < n and text[i + 1] == "\\":
                j = text.find("'", i + 2)
                j = n if j < 0 else j + 1
                out.append(" " * (j - i))
                i = j
            elif i + 2 < n and text[i + 2] == "'":
                out.append("   ")
                i += 3
            else:  # a lifetime or label
                out.append(" ")
                i += 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


@dataclass
class _Tok:
    text: str
    line: int


def _tokens(code: str) -> list[_Tok]:
    toks = []
    for m in re.finditer(r"\$?[A-Za-z_][A-Za-z0-9_]*|::|\S", code):
        toks.append(_Tok(m.group(0), code.count("\n", 0, m.start()) + 1))
    return toks


def _skip_item(toks: list[_Tok], i: int) -> int:
    """Index just past the item starting at ``i`` (ends at ``;`` or ``}``)."""
    depth = 0
    while i < len(toks):
        t = toks[i].text
        if t in "([":
            depth += 1
        elif t in ")]":
            depth -= 1
        elif t == "{":
            depth += 1
        elif t == "}":
            depth -= 1
            if depth == 0:
                return i + 1
        elif t == ";" and depth == 0:
            return i + 1
        i += 1
    return i


def _attr_end(toks: list[_Tok], i: int) -> int:
    """Index past the attribute ``#[...]`` starting at ``i``."""
    depth = 0
    j = i + 1
    while j < len(toks):
        if toks[j].text == "[":
            depth += 1
        elif toks[j].text == "]":
            depth -= 1
            if depth == 0:
                return j + 1
        j += 1
    return j


def _is_cfg_test(toks: list[_Tok], i: int, end: int) -> bool:
    inner = [t.text for t in toks[i + 2 : end - 1]]
    return inner[:1] == ["cfg"] and "test" in inner and "not" not in inner


# ----------------------------------------------------------------------------
# Rust module trees.


@dataclass
class RustFile:
    """One source file of a crate's module tree."""

    path: Path
    module: tuple[str, ...]
    is_test: bool = False
    mod_rs: bool = True
    #: Child modules: name -> file (``None`` for an inline module).
    children: dict[str, RustFile | None] = field(default_factory=dict)
    #: Lines counted (non-blank, outside tests).
    lines: int = 0
    #: Paths named: (line, absolute segments).
    paths: list[tuple[int, tuple[str, ...]]] = field(default_factory=list)
    #: Paths that start with a plain name: (line, module they appear in, segments).
    relative: list[tuple[int, tuple[str, ...], tuple[str, ...]]] = field(default_factory=list)


class CrateTree:
    """The files of one crate root (``lib.rs``, ``main.rs`` or a bin)."""

    def __init__(self, root: Path):
        self.root = root
        self.files: dict[Path, RustFile] = {}
        self.problems: list[str] = []
        self._load(root, (), is_test=False, mod_rs=True)

    def _load(self, path: Path, module: tuple[str, ...], is_test: bool, mod_rs: bool) -> RustFile:
        rf = RustFile(path=path, module=module, is_test=is_test, mod_rs=mod_rs)
        self.files[path] = rf
        text = path.read_text(encoding="utf-8")
        code = _strip_rust(text)
        toks = _tokens(code)
        test_lines: set[int] = set()
        pending_path: str | None = None
        pending_test = False
        raw_attrs = re.findall(r'#\[path\s*=\s*"([^"]+)"\]', text)
        attr_iter = iter(raw_attrs)
        i = 0
        while i < len(toks):
            t = toks[i].text
            if t == "#" and i + 1 < len(toks) and toks[i + 1].text in ("[", "!"):
                start = i + 1 if toks[i + 1].text == "[" else i + 2
                end = _attr_end(toks, start - 1 if toks[i + 1].text == "[" else i + 1)
                words = [x.text for x in toks[start:end]]
                if words[1:2] == ["path"]:
                    pending_path = next(attr_iter, None)
                if toks[i + 1].text == "[" and _is_cfg_test(toks, i, end):
                    pending_test = True
                i = end
                continue
            if pending_test:
                # The whole next item is test code.
                j = _skip_item(toks, i)
                first, last = toks[i].line, toks[j - 1].line if j - 1 < len(toks) else toks[-1].line
                test_lines.update(range(first, last + 1))
                self._mods_in(toks, i, j, rf, test=True, path_attr=pending_path)
                pending_test, pending_path = False, None
                i = j
                continue
            if t == "mod" and i + 2 < len(toks) and _IDENT.fullmatch(toks[i + 1].text):
                name = toks[i + 1].text
                if toks[i + 2].text == ";":
                    rf.children[name] = self._child(rf, name, pending_path, is_test)
                    pending_path = None
                    i += 3
                    continue
                if toks[i + 2].text == "{":
                    rf.children[name] = None
                    # Paths inside an inline module resolve relative to it.
                    j = _skip_item(toks, i)
                    self._paths(toks[i + 3 : j - 1], rf, module + (name,))
                    i = j
                    continue
            pending_path = None
            if t == "use":
                j = _skip_item(toks, i)
                self._use(toks[i + 1 : j - 1], rf, module)
                i = j
                continue
            j = i + 1
            while j < len(toks) and toks[j].text not in ("#", "mod", "use"):
                j += 1
            self._paths(toks[i:j], rf, module)
            i = j
        lines = text.splitlines()
        rf.lines = sum(1 for k, s in enumerate(lines, 1) if s.strip() and k not in test_lines)
        return rf

    def _mods_in(self, toks, i, j, rf, test, path_attr):
        """Load the files of ``mod x;`` declarations inside a test item."""
        words = [t.text for t in toks[i:j]]
        if words[:1] == ["pub"]:
            words = words[1:]
        if len(words) == 3 and words[0] == "mod" and words[2] == ";":
            rf.children[words[1]] = self._child(rf, words[1], path_attr, test)

    def _child(self, parent: RustFile, name: str, path_attr: str | None, is_test: bool):
        base = parent.path.parent
        if path_attr is not None:
            candidates = [base / path_attr]
        else:
            if not parent.mod_rs:
                base = base / parent.path.stem
            candidates = [base / f"{name}.rs", base / name / "mod.rs"]
        for c in candidates:
            if c.is_file():
                c = c.resolve()
                if c in self.files:
                    return self.files[c]
                return self._load(c, parent.module + (name,), is_test, c.name == "mod.rs")
        self.problems.append(f"{parent.path}: module file for `mod {name};` not found")
        return None

    def _use(self, toks: list[_Tok], rf: RustFile, module: tuple[str, ...]):
        for line, segs in _use_paths(toks):
            self._record(rf, module, line, segs, in_use=True)

    def _paths(self, toks: list[_Tok], rf: RustFile, module: tuple[str, ...]):
        k = 0
        while k < len(toks):
            t = toks[k]
            prev = toks[k - 1].text if k else ""
            if _IDENT.fullmatch(t.text) and prev != "::" and k + 1 < len(toks) and toks[k + 1].text == "::":
                segs = [t.text]
                m = k + 1
                while m + 1 < len(toks) and toks[m].text == "::" and _IDENT.fullmatch(toks[m + 1].text):
                    segs.append(toks[m + 1].text)
                    m += 2
                if prev == "in" and k >= 2 and toks[k - 2].text == "(":
                    k = m  # pub(in path): a visibility, not a dependency
                    continue
                self._record(rf, module, t.line, tuple(segs), in_use=False)
                k = m
            else:
                k += 1

    def _record(self, rf, module, line, segs, in_use):
        head = segs[0]
        if head == "crate":
            rf.paths.append((line, segs[1:]))
        elif head in ("super", "self"):
            base = list(module)
            rest = list(segs)
            while rest and rest[0] in ("super", "self"):
                if rest[0] == "super":
                    base = base[:-1]
                rest = rest[1:]
            rf.paths.append((line, tuple(base) + tuple(rest)))
        else:
            # Maybe a relative path into a child module: resolved once the
            # whole tree is known (see `edges`).
            rf.relative.append((line, tuple(module), tuple(segs)))

    def _module_file(self, module):
        """The file and the child names of ``module`` (inline modules: theirs)."""
        node = self.files[self.root.resolve()] if self.root.resolve() in self.files else None
        if node is None:
            return None
        children = node.children
        for s in module:
            if s not in children:
                return None
            nxt = children[s]
            if nxt is None:
                return node, {}
            node = nxt
            children = node.children
        return node, children

    def resolve(self, segs: tuple[str, ...]) -> RustFile | None:
        """The file that the path ``crate::segs`` leads into."""
        node = self.files.get(self.root.resolve())
        for s in segs:
            if node is None or s not in node.children or node.children[s] is None:
                break
            node = node.children[s]
        return node

    def edges(self):
        """File dependencies: {file: {target: first line naming it}}."""
        out: dict[Path, dict[Path, int]] = {}
        for rf in self.files.values():
            if rf.is_test:
                continue
            named = list(rf.paths)
            for line, module, segs in rf.relative:
                cur = self._module_file(module)
                if cur is not None and segs[0] in cur[1]:
                    named.append((line, module + segs))
            for line, segs in named:
                tgt = self.resolve(segs)
                if tgt is None or tgt.path == rf.path or tgt.is_test:
                    continue
                out.setdefault(rf.path, {}).setdefault(tgt.path, line)
        return out


def _use_paths(toks: list[_Tok]):
    """Expand a use tree into (line, segments) leaves."""
    texts = [t.text for t in toks]
    if texts and texts[0] == "::":
        return []

    def tree(i, prefix):
        segs = list(prefix)
        line = toks[i].line if i < len(toks) else 0
        leaves = []
        while i < len(toks):
            t = texts[i]
            if t == "{":
                i += 1
                while i < len(toks) and texts[i] != "}":
                    sub, i = tree(i, segs)
                    leaves.extend(sub)
                    if i < len(toks) and texts[i] == ",":
                        i += 1
                return leaves, i + 1
            if t == "*":
                leaves.append((line, tuple(segs)))
                return leaves, i + 1
            if t in (",", "}"):
                break
            if t == "as":
                i += 2
                break
            if t == "::":
                i += 1
                continue
            if _IDENT.fullmatch(t):
                if t == "self" and segs and i > 0 and texts[i - 1] in ("{", ","):
                    pass
                else:
                    segs.append(t)
            i += 1
        leaves.append((line, tuple(segs)))
        return leaves, i

    leaves, _ = tree(0, [])
    return [(ln, s) for ln, s in leaves if s]


def _sccs(graph: dict[Path, dict[Path, int]]):
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]
    nodes = set(graph) | {t for v in graph.values() for t in v}

    def strong(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, {}):
            if w not in index:
                strong(w)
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
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(nodes):
        if v not in index:
            strong(v)
    return out


# ----------------------------------------------------------------------------
# The repository walk.


def _source_files(root: Path, suffixes: tuple[str, ...]):
    found = []
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if d not in SKIP_DIRS)
        found.extend(Path(dirpath) / f for f in filenames if Path(f).suffix in suffixes)
    yield from sorted(found)


def _crate_roots(root: Path):
    """Every crate root (lib, main, bins) of every package under ``root``."""
    for manifest in _source_files(root, (".toml",)):
        if manifest.name != "Cargo.toml":
            continue
        data = tomllib.loads(manifest.read_text(encoding="utf-8"))
        if "package" not in data:
            continue
        d = manifest.parent
        lib = d / data.get("lib", {}).get("path", "src/lib.rs")
        for cand in [lib, d / "src/main.rs", *sorted((d / "src/bin").glob("*.rs"))]:
            if cand.is_file():
                yield d, cand


def _in_tests(rel: Path) -> bool:
    return "tests" in rel.parts[:-1] or rel.name in ("tests.rs",) or rel.name.startswith("test_")


def check(root: Path) -> list[str]:
    """Every violation of the two rules under ``root``, as messages."""
    root = root.resolve()
    problems: list[str] = []
    counted: dict[Path, int] = {}
    test_files: set[Path] = set()
    for crate_dir, crate_root in _crate_roots(root):
        rel_dir = crate_dir.relative_to(root).as_posix()
        forbids = "#![forbid(unsafe_code)]" in crate_root.read_text(encoding="utf-8")
        if rel_dir not in UNSAFE_ALLOWED and not forbids:
            problems.append(f"{crate_root.relative_to(root)}: no #![forbid(unsafe_code)]")
        tree = CrateTree(crate_root.resolve())
        problems.extend(tree.problems)
        for rf in tree.files.values():
            if rf.is_test:
                test_files.add(rf.path)
            else:
                counted[rf.path] = rf.lines
        graph = tree.edges()
        for comp in _sccs(graph):
            names = ", ".join(str(p.relative_to(root)) for p in comp)
            lines = [f"import cycle in crate {crate_dir.relative_to(root) or '.'}: {names}"]
            members = set(comp)
            for a in comp:
                for b, ln in sorted(graph.get(a, {}).items()):
                    if b in members:
                        lines.append(f"    {a.relative_to(root)}:{ln} uses {b.relative_to(root)}")
            problems.append("\n".join(lines))
    for p in _source_files(root, (".rs", ".py", ".js", ".mjs")):
        rel = p.relative_to(root)
        if _in_tests(rel) or p.resolve() in test_files:
            continue
        if p.suffix == ".rs":
            n = counted.get(p.resolve())
            if n is None:
                n = _count_rust(p)
        else:
            n = sum(1 for s in p.read_text(encoding="utf-8").splitlines() if s.strip())
        if n > MAX_LINES:
            problems.append(f"{rel}: {n} non-blank lines outside tests (at most {MAX_LINES})")
    return problems


def _count_rust(path: Path) -> int:
    """Non-blank lines outside ``#[cfg(test)]`` items of a file in no tree."""
    text = path.read_text(encoding="utf-8")
    toks = _tokens(_strip_rust(text))
    test_lines: set[int] = set()
    i = 0
    while i < len(toks):
        if toks[i].text == "#" and i + 1 < len(toks) and toks[i + 1].text == "[":
            end = _attr_end(toks, i + 1)
            if _is_cfg_test(toks, i, end) and end < len(toks):
                j = _skip_item(toks, end)
                test_lines.update(range(toks[end].line, toks[j - 1].line + 1))
                i = j
                continue
            i = end
            continue
        i += 1
    return sum(1 for k, s in enumerate(text.splitlines(), 1) if s.strip() and k not in test_lines)


def main(argv: list[str] | None = None) -> int:
    """Command line: check ROOT (default: the current folder)."""
    ap = argparse.ArgumentParser(
        prog="python -m auvtools.guard",
        description="Fail on import cycles inside a Rust crate and on source files over "
        f"{MAX_LINES} non-blank lines outside their tests.",
    )
    ap.add_argument("root", nargs="?", default=".", type=Path, help="repository root")
    args = ap.parse_args(argv)
    problems = check(args.root)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} structure problem(s)", file=sys.stderr)
        return 1
    print(f"structure: no import cycle inside a crate, no source file over {MAX_LINES} non-blank lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
