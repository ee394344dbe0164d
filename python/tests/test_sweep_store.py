"""soc.open_sweep against stores in awkward places and stores that are not what they claim: the name
is the file's whole name, a store in a read-only folder reads without being changed, and every
malformed store is a soc.ConfigError naming the file."""
import hashlib
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile

import pytest

import soc

ROOT = os.environ.get("SOC_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))
SOC_BIN = os.environ.get("SOC_BIN", os.path.join(ROOT, "build", "soc"))

SWEEP = """experiment = "maze"
runs = 2
agents = ["frustration"]
[set]
"maze.epochs" = 4
"maze.switch_after" = [2]
"maze.cap" = 50
[[axis]]
key = "agents.frustration.leak"
values = [0.5, 1.0]
"""


@pytest.fixture(scope="module")
def store(tmp_path_factory):
    """A finished store of two cells, made by the soc command."""
    folder = tmp_path_factory.mktemp("store")
    (folder / "s.toml").write_text(SWEEP)
    path = folder / "s.sqlite"
    subprocess.run([SOC_BIN, "sweep", str(folder / "s.toml"), "--store", str(path), "--quiet"], check=True,
                   stdout=subprocess.DEVNULL)
    return path


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def check_store(s):
    assert s.experiment == "maze" and s.axes == ["agents.frustration.leak"]
    assert list(s.cells["agents.frustration.leak"]) == [0.5, 1.0]
    assert len(s.runs) == 2 * 2
    assert "2 of 2 cells done" in repr(s)


@pytest.mark.parametrize("name", ["a#b.sqlite", "a?mode=rwc", "100%.sqlite", "a%23b.sqlite", "with space.sqlite"])
def test_open_sweep_takes_the_whole_name(store, tmp_path, name):
    shutil.copy(store, tmp_path / name)
    before = sorted(os.listdir(tmp_path))
    with soc.open_sweep(tmp_path / name) as s:
        check_store(s)
    # Nothing else opened or created: no file "a", no journal beside the store.
    assert sorted(os.listdir(tmp_path)) == before


def test_open_sweep_changes_nothing(store, tmp_path):
    shutil.copy(store, tmp_path / "s.sqlite")
    digest = sha256(tmp_path / "s.sqlite")
    with soc.open_sweep(tmp_path / "s.sqlite") as s:
        check_store(s)
        s.summary, s.claims  # noqa: B018
    assert sha256(tmp_path / "s.sqlite") == digest
    assert os.listdir(tmp_path) == ["s.sqlite"]  # no -wal or -shm left beside a store no sweep is writing


READER = """
import hashlib, os, sys
import soc
path = sys.argv[1]
with soc.open_sweep(path) as s:
    assert s.experiment == "maze" and s.axes == ["agents.frustration.leak"], (s.experiment, s.axes)
    assert len(s.cells) == 2 and len(s.runs) == 4 and len(s.summary) > 0
    print(repr(s))
"""


def test_open_sweep_reads_a_store_in_a_read_only_folder(store):
    # A folder nobody may write: the reader runs as "nobody" when the tests run as root (root writes anyway).
    folder = tempfile.mkdtemp(prefix="soc-ro-")
    try:
        path = os.path.join(folder, "s.sqlite")
        shutil.copy(store, path)
        os.chmod(path, 0o444)
        os.chmod(folder, 0o555)
        digest = sha256(path)
        user = {"user": "nobody"} if os.geteuid() == 0 else {}
        done = subprocess.run([sys.executable, "-c", READER, path], capture_output=True, text=True,
                              env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)), cwd="/", **user)
        assert done.returncode == 0, done.stderr
        assert "2 of 2 cells done" in done.stdout
        assert os.listdir(folder) == ["s.sqlite"]  # no -wal, no -shm
        assert sha256(path) == digest
    finally:
        os.chmod(folder, 0o755)
        shutil.rmtree(folder)


def damaged(store, folder, sql):
    path = folder / "bad.sqlite"
    shutil.copy(store, path)
    db = sqlite3.connect(path)
    db.executescript(sql)
    db.commit()
    db.close()
    return path


@pytest.mark.parametrize("sql, says", [
    ("DELETE FROM meta WHERE key = 'experiment';", "meta has no experiment"),
    ("DELETE FROM meta WHERE key = 'axes';", "meta has no axes"),
    ("DELETE FROM meta WHERE key = 'format';", "meta has no format"),
    ("UPDATE meta SET value = '[not json' WHERE key = 'axes';", "axes"),
    ("UPDATE meta SET value = '{\"a\": 1}' WHERE key = 'axes';", "axes"),
    ("UPDATE meta SET value = '[\"other.key\"]' WHERE key = 'axes';", "columns"),
    ("UPDATE meta SET value = '99' WHERE key = 'format';", "format 99"),
    ("UPDATE meta SET value = 'nothing' WHERE key = 'experiment';", "nothing"),
    ("DROP TABLE meta;", "meta"),
])
def test_open_sweep_refuses_a_malformed_store_with_a_config_error(store, tmp_path, sql, says):
    path = damaged(store, tmp_path, sql)
    with pytest.raises(soc.ConfigError, match=says) as e:
        soc.open_sweep(path)
    assert "bad.sqlite" in str(e.value)


def test_open_sweep_refuses_what_is_not_a_store(tmp_path):
    (tmp_path / "text.sqlite").write_text("no database here\n" * 10)
    (tmp_path / "empty.sqlite").write_bytes(b"")
    other = sqlite3.connect(tmp_path / "other.sqlite")
    other.execute("CREATE TABLE t (x)")
    other.commit()
    other.close()
    for name in ("text.sqlite", "empty.sqlite", "other.sqlite"):
        with pytest.raises(soc.ConfigError, match="not a soc sweep store") as e:
            soc.open_sweep(tmp_path / name)
        assert name in str(e.value)


def test_inspect_store_says_what_the_store_holds(store):
    info = soc._soc.inspect_store(str(store))
    assert info["format"] == 1 and info["experiment"] == "maze" and info["axes"] == ["agents.frustration.leak"]
    assert info["cells"] == 2 and info["done"] == 2
    assert {"meta", "cells", "runs", "summary", "claims"} <= set(info["tables"]) and "epochs" not in info["tables"]


def test_open_sweep_reads_beside_a_sweep_at_work(store, tmp_path):
    # While a sweep holds the store's lock, it is read as a reader beside the writer (not as immutable).
    import fcntl

    path = tmp_path / "s.sqlite"
    shutil.copy(store, path)
    with open(str(path) + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        assert "immutable" not in soc._soc.inspect_store(str(path))["uri"]
        with soc.open_sweep(path) as s:
            check_store(s)
    (tmp_path / "fresh").mkdir()
    shutil.copy(store, tmp_path / "fresh" / "s.sqlite")
    # In a folder that can be written it is read as a reader beside any writer, never as immutable
    # (a writer may start); a finished store is in DELETE mode, so nothing is made beside it.
    fresh = tmp_path / "fresh" / "s.sqlite"
    assert soc._soc.inspect_store(str(fresh))["uri"].endswith("?mode=ro")
    with soc.open_sweep(fresh) as s:
        check_store(s)
    assert sorted(p.name for p in fresh.parent.iterdir()) == ["s.sqlite"]
