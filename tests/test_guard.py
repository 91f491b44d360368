"""The structure guard (auvtools.guard) on planted crates and files."""

from pathlib import Path

from auvtools import guard

REPO = Path(__file__).resolve().parents[1]


def _crate(root: Path, files: dict[str, str], name: str = "planted") -> Path:
    d = root / name
    (d / "src").mkdir(parents=True)
    (d / "Cargo.toml").write_text(f'[package]\nname = "{name}"\nversion = "0.1.0"\n')
    for rel, text in files.items():
        if rel == "src/lib.rs":
            text = "#![forbid(unsafe_code)]\n" + text
        p = d / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return d


def test_a_planted_cycle_between_two_files_fails(tmp_path):
    _crate(
        tmp_path,
        {
            "src/lib.rs": "mod a;\nmod b;\n",
            "src/a.rs": "use crate::b::B;\npub struct A(pub B);\n",
            "src/b.rs": "pub struct B;\nfn f() -> crate::a::A { todo!() }\n",
        },
    )
    problems = guard.check(tmp_path)
    assert len(problems) == 1
    text = problems[0]
    assert text.startswith("import cycle in crate planted:")
    assert "planted/src/a.rs:1 uses planted/src/b.rs" in text
    assert "planted/src/b.rs:2 uses planted/src/a.rs" in text
    assert guard.main([str(tmp_path)]) == 1


def test_a_child_importing_its_parent_back_through_a_reexport_fails(tmp_path):
    _crate(
        tmp_path,
        {
            "src/lib.rs": "pub mod m;\n",
            "src/m/mod.rs": "mod c;\npub use c::C;\npub struct P;\n",
            "src/m/c.rs": "use super::P;\npub struct C(pub P);\n",
        },
    )
    [problem] = guard.check(tmp_path)
    assert "planted/src/m/c.rs:1 uses planted/src/m/mod.rs" in problem
    assert "planted/src/m/mod.rs:2 uses planted/src/m/c.rs" in problem


def test_use_trees_resolve_to_the_defining_files(tmp_path):
    # The parent re-exports its children; the children name each other by
    # their own paths (a brace group included), so there is no cycle.
    _crate(
        tmp_path,
        {
            "src/lib.rs": "pub mod m;\npub use m::{a::A, b::B};\n",
            "src/m/mod.rs": "pub mod a;\npub mod b;\npub use self::a::A;\n",
            "src/m/a.rs": "pub struct A;\n",
            "src/m/b.rs": "use crate::m::{a::A, a};\npub struct B(pub A);\n"
            "// crate::m::B in a comment is no dependency\n"
            'const S: &str = "super::super";\n',
        },
    )
    assert guard.check(tmp_path) == []
    assert guard.main([str(tmp_path)]) == 0


def test_test_code_is_left_out_of_the_graph(tmp_path):
    _crate(
        tmp_path,
        {
            "src/lib.rs": "mod a;\nmod b;\n",
            "src/a.rs": "use crate::b::B;\npub struct A(B);\n#[cfg(test)]\nmod tests {\n    use crate::b::B;\n}\n",
            "src/b.rs": "pub struct B;\n#[cfg(test)]\nmod tests;\n",
            "src/b/tests.rs": "use crate::a::A;\n",
        },
    )
    assert guard.check(tmp_path) == []


def test_files_over_the_limit_outside_their_tests_fail(tmp_path):
    n = guard.MAX_LINES
    body = "".join(f"pub const C{i}: u32 = {i};\n\n" for i in range(n + 1))
    tests = "#[cfg(test)]\nmod tests {\n" + "".join(f"    // {i}\n" for i in range(n)) + "}\n"
    _crate(
        tmp_path,
        {
            "src/lib.rs": "mod big;\nmod small;\n",
            "src/big.rs": body,
            "src/small.rs": "pub const X: u32 = 1;\n" + tests,
        },
    )
    (tmp_path / "tools").mkdir()
    (tmp_path / "tools" / "long.py").write_text("x = 1\n" * (n + 1))
    (tmp_path / "tools" / "short.py").write_text("x = 1\n" * n)
    (tmp_path / "web" / "tests").mkdir(parents=True)
    (tmp_path / "web" / "page.js").write_text("let x;\n\n" * (n + 1))
    (tmp_path / "web" / "tests" / "t.test.mjs").write_text("let x;\n" * (n + 1))
    problems = guard.check(tmp_path)
    assert sorted(problems) == [
        f"planted/src/big.rs: {n + 1} non-blank lines outside tests (at most {n})",
        f"tools/long.py: {n + 1} non-blank lines outside tests (at most {n})",
        f"web/page.js: {n + 1} non-blank lines outside tests (at most {n})",
    ]


def test_a_crate_without_forbid_unsafe_code_fails(tmp_path):
    _crate(tmp_path, {"src/lib.rs": "pub mod a;\n", "src/a.rs": "pub struct A;\n"})
    (tmp_path / "planted" / "src" / "bin").mkdir()
    (tmp_path / "planted" / "src" / "bin" / "tool.rs").write_text("fn main() {}\n")
    assert guard.check(tmp_path) == ["planted/src/bin/tool.rs: no #![forbid(unsafe_code)]"]


def test_the_repository_keeps_its_structure():
    assert guard.check(REPO) == []
