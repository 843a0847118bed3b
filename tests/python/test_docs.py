"""docs/python.md runs as written: its ```python blocks in order, in one namespace, in a fresh
folder; a ```yaml block whose first line is `# file: NAME` is written to NAME first."""

import os
import re

DOC = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "python.md")


def blocks():
    text = open(DOC).read()
    return re.findall(r"```(python|yaml)\n(.*?)```", text, flags=re.S)


def test_the_walk_through_runs(tmp_path, monkeypatch):
    found = blocks()
    assert sum(1 for lang, _ in found if lang == "python") >= 5
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__docs__"}
    for lang, code in found:
        if lang == "yaml":
            first = code.splitlines()[0]
            m = re.match(r"#\s*file:\s*(\S+)", first)
            if m:
                (tmp_path / m.group(1)).write_text(code)
            continue
        exec(compile(code, DOC, "exec"), namespace)
    # What the walk-through promises to leave behind.
    assert (tmp_path / "compare" / "summary.json").exists()
