"""The documented commands are all classified (tests/doc_commands.py):
a new command in a README or docs/ file with no plan, a plan whose command
the docs dropped, an untagged fenced block, or a "covered elsewhere" whose
script no longer holds the command fails here in seconds; the commands
themselves run in tests/run_all.sh's step 6."""

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "tests" / "doc_commands.py"

pytestmark = pytest.mark.skipif(not (REPO / ".git").exists(),
                                reason="needs the git checkout (git ls-files)")


def _module():
    spec = importlib.util.spec_from_file_location("doc_commands", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["doc_commands"] = mod
    spec.loader.exec_module(mod)
    return mod


def test_every_documented_command_is_classified():
    proc = subprocess.run([sys.executable, str(SCRIPT), "--list"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr + proc.stdout[-2000:]
    assert "0 problem(s)" in proc.stdout


def test_the_two_readme_commands_are_planned():
    dc = _module()
    rows, _ = dc.classify(["README.md"])
    planned = {cmd: plan for _, cmd, plan in rows}
    assert planned["pip install '.[plot]' && python -m pyaoa reproduce"] == dc.RUN
    covered = planned["bash tests/run_all.sh"]
    assert isinstance(covered, dc.Covered) and covered.path == ".ci/run"


def test_an_unclassified_command_is_a_problem(tmp_path, monkeypatch):
    dc = _module()
    doc = tmp_path / "NEW.md"
    doc.write_text("```sh\nmake something-new   # a new recipe\n```\n\n```\nuntagged\n```\n")
    monkeypatch.setattr(dc, "ROOT", tmp_path)
    rows, problems = dc.classify(["NEW.md"])
    assert rows == []
    assert any("not classified" in p and "make something-new" in p for p in problems)
    assert any("no language" in p for p in problems)


def test_commands_join_continuations_and_drop_comments():
    dc = _module()
    b = dc.Block("X.md", 1, "sh", "# a comment\nfoo \\\n    --bar 'a # b'  # trailing\n\nbaz\n")
    assert dc.commands(b) == ["foo --bar 'a # b'", "baz"]


def test_a_command_whose_tool_is_missing_is_skipped_but_not_in_ci(monkeypatch, tmp_path):
    """NEEDS_TOOLS: without the tool a command is SKIPPED with a message,
    except under CI=true, where it runs (and so fails)."""
    dc = _module()
    cmd = next(iter(dc.NEEDS_TOOLS))
    rows = [(dc.Block("D.md", 3, "sh", cmd), cmd, dc.RUN)]
    monkeypatch.setattr(dc.shutil, "which", lambda tool: None)
    monkeypatch.setenv("CI", "false")
    script = dc.script_for("D.md", rows, tmp_path / "r", tmp_path / "p")
    assert "SKIPPED D.md:3: needs" in script and f"\n{cmd}\n" not in script
    monkeypatch.setenv("CI", "true")
    script = dc.script_for("D.md", rows, tmp_path / "r", tmp_path / "p")
    assert f"\n{cmd}\n" in script and "SKIPPED" not in script
    # every command that needs a tool is a documented one
    assert set(dc.NEEDS_TOOLS) <= set(dc.PLAN)
