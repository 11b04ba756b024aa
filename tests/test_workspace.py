"""The working copy (tools/workspace.py): lessons copied once, never overwritten, reset on request."""

import json

import pytest
from checkout import CHECKOUT, load_script

workspace = load_script("tools/workspace.py")


@pytest.fixture
def repo(tmp_path):
    """A repository with two committed lessons."""
    (tmp_path / "notebooks").mkdir()
    for name in ("00_overview.ipynb", "07_example_I_rolling.ipynb", "instructor_guide.ipynb"):
        (tmp_path / "notebooks" / name).write_text(json.dumps({"cells": [], "name": name}))
    return tmp_path


def test_prepare_copies_every_lesson_into_the_git_ignored_workspace(repo):
    made = workspace.prepare(repo)
    assert sorted(path.name for path in made) == ["00_overview.ipynb", "07_example_I_rolling.ipynb"]
    assert (repo / "workspace" / "07_example_I_rolling.ipynb").read_text() == (
        repo / "notebooks" / "07_example_I_rolling.ipynb").read_text()
    ignored = (CHECKOUT / ".gitignore").read_text().split()
    assert "workspace/" in ignored


def test_prepare_never_overwrites_the_students_work(repo):
    workspace.prepare(repo)
    copy = repo / "workspace" / "07_example_I_rolling.ipynb"
    copy.write_text("my answers")
    assert workspace.prepare(repo) == []
    assert copy.read_text() == "my answers"


def test_reset_keeps_the_students_copy_aside_and_restores_the_lesson(repo):
    workspace.prepare(repo)
    copy = repo / "workspace" / "07_example_I_rolling.ipynb"
    copy.write_text("my answers")
    workspace.reset(repo, "07")
    assert copy.read_text() == (repo / "notebooks" / "07_example_I_rolling.ipynb").read_text()
    kept = list((repo / "workspace").glob("07_example_I_rolling.before-reset-*.ipynb"))
    assert [path.read_text() for path in kept] == ["my answers"]


@pytest.mark.parametrize("number", ["7", "99", "", "ab"])
def test_reset_names_the_lessons_it_knows(repo, number):
    with pytest.raises(SystemExit, match="NB: expected a lesson number, one of 00, 07"):
        workspace.reset(repo, number)


def test_the_committed_lessons_are_untouched(repo):
    before = {path.name: path.read_text() for path in (repo / "notebooks").iterdir()}
    workspace.prepare(repo)
    workspace.reset(repo, "00")
    assert {path.name: path.read_text() for path in (repo / "notebooks").iterdir()} == before


def test_the_instructor_guide_with_its_worked_answers_is_not_copied(repo):
    workspace.prepare(repo)
    assert not (repo / "workspace" / "instructor_guide.ipynb").exists()
