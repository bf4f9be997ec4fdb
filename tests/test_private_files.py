"""Generated flows and the run folder's lock in shared folders (review issue 27, item 6):
nothing planted in the temporary folder is trusted, followed or written through, a
folder of someone else's is not used, concurrent writers do not collide, and a run
leaves no lock behind."""

from __future__ import annotations

import multiprocessing
import os
import stat
import tempfile
from pathlib import Path

import pytest

from sumo_erss.cli import main
from sumo_erss.errors import InputError
from sumo_erss.metrics.folder_lock import folder_lock
from sumo_erss.scenario.flows import write_flows
from sumo_erss.scenario.zone_scenario import pick_zone

ROOT = Path(__file__).resolve().parents[1]
NET = ROOT / "networks" / "onramp" / "onramp.net.xml"
VICTIM_TEXT = "a file of the user's own, outside the temporary folder\n"


@pytest.fixture
def tmpdir_of_test(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The system temporary folder is this test's own folder."""
    shared = tmp_path / "tmp"
    shared.mkdir()
    shared.chmod(0o1777)  # as /tmp: anyone may create a name there
    monkeypatch.setattr(tempfile, "tempdir", str(shared))
    return shared


def _flows_name() -> str:
    """The content-hash name of the generated route file for --demand 123,45."""
    with tempfile.TemporaryDirectory() as scratch:
        saved, tempfile.tempdir = tempfile.tempdir, scratch
        try:
            return write_flows(NET, pick_zone(NET, None), 123.0, 45.0).name
        finally:
            tempfile.tempdir = saved


def _assert_private(path: Path) -> None:
    st = os.stat(path.parent, follow_symlinks=False)
    assert stat.S_ISDIR(st.st_mode) and st.st_uid == os.getuid()
    assert not st.st_mode & 0o077, oct(st.st_mode)
    assert not path.is_symlink() and stat.S_ISREG(os.lstat(path).st_mode)


@pytest.mark.parametrize("planted", ["route", "tmp"])
def test_links_planted_at_the_predictable_names_are_not_followed(
    tmpdir_of_test: Path, tmp_path: Path, planted: str
) -> None:
    name = _flows_name()
    victim = tmp_path / "victim.txt"
    victim.write_text(VICTIM_TEXT)
    for folder in (
        tmpdir_of_test / "sumo-erss-flows",
        tmpdir_of_test / f"sumo-erss-flows-{os.getuid()}",
    ):
        folder.mkdir(mode=0o700)
        target = folder / (name if planted == "route" else name.replace(".rou.xml", ".rou.tmp"))
        target.symlink_to(victim)
    zone = pick_zone(NET, None)
    path = write_flows(NET, zone, 123.0, 45.0)
    assert victim.read_text() == VICTIM_TEXT  # nothing written through a link
    _assert_private(path)
    text = path.read_text(encoding="utf-8")
    assert text.startswith("<?xml") and 'vehsPerHour="45"' in text
    assert text.count("<flow ") == 2


def test_a_route_file_planted_in_the_folder_is_not_read_as_ours(tmpdir_of_test: Path) -> None:
    name = _flows_name()
    for folder in (
        tmpdir_of_test / "sumo-erss-flows",
        tmpdir_of_test / f"sumo-erss-flows-{os.getuid()}",
    ):
        folder.mkdir(mode=0o700)
        (folder / name).write_text("<routes><!-- planted --></routes>\n")
    path = write_flows(NET, pick_zone(NET, None), 123.0, 45.0)
    assert "planted" not in path.read_text(encoding="utf-8")
    assert path.read_text(encoding="utf-8").count("<flow ") == 2


def test_a_folder_of_someone_else_is_not_used(tmpdir_of_test: Path) -> None:
    """The folder at the name is someone else's (root: given to nobody) or open to all:
    the flows go into a private folder of this user's instead, with no error."""
    for folder in (
        tmpdir_of_test / "sumo-erss-flows",
        tmpdir_of_test / f"sumo-erss-flows-{os.getuid()}",
    ):
        folder.mkdir()
        folder.chmod(0o777)
        if os.getuid() == 0:
            os.chown(folder, 65534, 65534)
    path = write_flows(NET, pick_zone(NET, None), 123.0, 45.0)
    _assert_private(path)
    assert path.parent.parent == tmpdir_of_test
    assert path.parent.name.startswith("sumo-erss-flows-")
    assert path.parent.name != f"sumo-erss-flows-{os.getuid()}"


def test_an_unwritable_temporary_folder_is_a_one_line_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "no-such-folder"))
    with pytest.raises(InputError, match=r"--demand: the generated route file cannot be written"):
        write_flows(NET, pick_zone(NET, None), 123.0, 45.0)


def _write_many(shared: str, rounds: int) -> list[str]:
    tempfile.tempdir = shared
    zone = pick_zone(NET, None)
    texts = []
    for i in range(rounds):
        path = write_flows(NET, zone, 100.0 + i % 3, 45.0)
        texts.append(path.read_text(encoding="utf-8"))
    return texts


def test_concurrent_writers_do_not_collide(tmpdir_of_test: Path, tmp_path: Path) -> None:
    """Four processes write the same three route files 15 times each at once: no
    error, every file read back whole, no temporary file left."""
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(4) as pool:
        results = pool.starmap(_write_many, [(str(tmpdir_of_test), 15)] * 4)
    reference = _write_many(str(tmp_path), 3)  # one writer alone, elsewhere
    tempfile.tempdir = str(tmpdir_of_test)
    for texts in results:
        assert texts == [reference[i % 3] for i in range(15)]
    folder = tmpdir_of_test / f"sumo-erss-flows-{os.getuid()}"
    assert sorted(p.suffixes[-2:] for p in folder.iterdir()) == [[".rou", ".xml"]] * 3


def test_a_link_planted_at_the_lock_is_refused_and_not_followed(tmp_path: Path) -> None:
    victim = tmp_path / "victim.txt"
    victim.write_text(VICTIM_TEXT)
    out = tmp_path / "run"
    (tmp_path / ".run.lock").symlink_to(victim)
    with (
        pytest.raises(InputError, match=r"--out .*\.run\.lock is a symbolic link"),
        folder_lock(out),
    ):
        pass
    assert victim.read_text() == VICTIM_TEXT


def test_the_lock_is_private_held_and_removed(tmp_path: Path) -> None:
    out = tmp_path / "run"
    lock = tmp_path / ".run.lock"
    with folder_lock(out):
        assert stat.S_IMODE(lock.stat().st_mode) & 0o077 == 0
        with (
            pytest.raises(InputError, match="another run is writing this folder"),
            folder_lock(out),
        ):
            pass
        assert lock.exists()  # the refused writer did not remove it
    assert not lock.exists()
    with folder_lock(out):  # free again
        pass
    assert not lock.exists()


def test_a_run_leaves_no_lock_behind(tmp_path: Path) -> None:
    out = tmp_path / "run"
    assert main(["run", "merge", "--seed", "1", "--out", str(out)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]
