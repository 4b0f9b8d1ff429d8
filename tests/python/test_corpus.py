"""Many fonts: `--fonts ... --jsonl` on the command line, glyphscan.corpus here and on a Dask LocalCluster of two
worker processes, all give the same records; a run stopped at any moment and resumed gives the same file as
one that was never stopped. Run by ctest (test `python`), as test_glyphscan.py is."""
import json
import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest

from glyphscan import corpus

EXE = os.environ["GLYPHSCAN_EXE"]
SOURCE = Path(os.environ["GLYPHSCAN_SOURCE_DIR"])
DATA = SOURCE / "tests" / "data"


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    """A small font library: the bundled fonts and the diff pair, one in a subfolder, and a broken font."""
    root = tmp_path_factory.mktemp("library")
    (root / "sub").mkdir()
    for f in ["DejaVuSans.ttf", "Cantarell-Regular.otf"]:
        shutil.copy(SOURCE / "fonts" / f, root / f)
    shutil.copy(DATA / "diff-old.ttf", root / "sub" / "diff-old.ttf")
    shutil.copy(DATA / "diff-new.ttf", root / "diff-new.ttf")
    (root / "broken.ttf").write_bytes(b"\0\1\0\0 not really a font")
    return root


def cli(*args, cwd=None):
    return subprocess.run([EXE, *args], capture_output=True, text=True, cwd=cwd)


def read_jsonl(path):
    return [json.loads(line) for line in Path(path).read_text(encoding="utf-8").splitlines()]


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as c:
            yield c


def test_folder_listing_matches_the_command_line(library):
    paths = corpus.fonts(library)
    assert [Path(p).name for p in paths] == ["Cantarell-Regular.otf", "DejaVuSans.ttf", "broken.ttf", "diff-new.ttf", "diff-old.ttf"]
    with pytest.raises(ValueError, match="neither a folder nor a list file"):
        corpus.fonts(library / "missing")


@pytest.mark.parametrize("command, cli_args, call", [
    ("compare", ["--sizes", "8,16", "--max-diff", "40"], lambda paths, c: corpus.compare(paths, sizes=[8, 16], max_diff=40, client=c)),
    ("lint", [], lambda paths, c: corpus.lint(paths, client=c)),
    ("info", [], lambda paths, c: corpus.info(paths, client=c)),
])
def test_records_are_the_same_here_on_a_cluster_and_on_the_command_line(library, tmp_path, client, command, cli_args, call):
    jsonl = tmp_path / "records.jsonl"
    r = cli(command, "--fonts", str(library), "--jsonl", str(jsonl), *cli_args)
    assert r.returncode == 2, r.stderr  # the broken font: its record says why, the others ran
    from_cli = read_jsonl(jsonl)
    assert len(from_cli) == 5
    assert [x["status"] for x in from_cli].count("error") == 1
    paths = corpus.fonts(library)
    here = call(paths, None)
    assert here == from_cli
    assert call(paths, client) == from_cli
    corpus.write_jsonl(here, tmp_path / "again.jsonl")
    assert (tmp_path / "again.jsonl").read_bytes() == jsonl.read_bytes()


def test_summary_records_leave_the_report_out(library, tmp_path):
    jsonl = tmp_path / "summary.jsonl"
    assert cli("compare", "--fonts", str(library), "--sizes", "8", "--records", "summary", "--jsonl", str(jsonl)).returncode == 2
    records = read_jsonl(jsonl)
    assert all(r["report"] is None for r in records)
    assert records == corpus.compare(corpus.fonts(library), sizes=[8], records="summary")
    assert [r["summary"] for r in records] == [r["summary"] for r in corpus.compare(corpus.fonts(library), sizes=[8])]
    assert jsonl.stat().st_size < 2000


def test_diff_of_two_folders(tmp_path, client):
    old, new = tmp_path / "old", tmp_path / "new"
    old.mkdir(), new.mkdir()
    shutil.copy(DATA / "diff-old.ttf", old / "Family.ttf")
    shutil.copy(DATA / "diff-new.ttf", new / "Family.ttf")
    shutil.copy(DATA / "diff-old.ttf", old / "Same.ttf")
    shutil.copy(DATA / "diff-old.ttf", new / "Same.ttf")
    shutil.copy(DATA / "diff-new.ttf", new / "Added.ttf")
    jsonl = tmp_path / "diff.jsonl"
    r = cli("diff", "--fonts", str(old), "--fonts", str(new), "--jsonl", str(jsonl), "--text", "AV", "--html", str(tmp_path / "index.html"))
    assert r.returncode == 1, r.stderr
    records = read_jsonl(jsonl)
    by_name = {Path(x["font"]).name: x for x in records}
    assert by_name["Same.ttf"]["failed"] is False and by_name["Same.ttf"]["score"] == 0
    assert by_name["Family.ttf"]["failed"] is True
    assert by_name["Family.ttf"]["report"]["summary"]["removed_codepoints"] == 1
    assert by_name["Added.ttf"]["summary"] == {"only_in": "new"}
    pairs = corpus.pairs(old, new)
    assert [Path(a or b).name for a, b in pairs] == ["Added.ttf", "Family.ttf", "Same.ttf"]
    without_pages = [{k: v for k, v in x.items() if k != "page"} for x in records]
    assert corpus.diff(pairs, text="AV") == without_pages
    assert corpus.diff(pairs, text="AV", client=client) == without_pages
    index = (tmp_path / "index.html").read_text(encoding="utf-8")
    for x in records:
        if "page" in x:
            assert (tmp_path / x["page"]).exists()
            assert x["page"] in index


def test_a_run_stopped_at_any_moment_and_resumed_gives_the_same_file(library, tmp_path):
    args = ["compare", "--fonts", str(library), "--sizes", "8,12,16,24", "--jobs", "1"]
    whole = tmp_path / "whole.jsonl"
    started = time.monotonic()
    assert cli(*args, "--jsonl", str(whole)).returncode == 2
    duration = time.monotonic() - started
    expected = whole.read_bytes()
    assert expected.count(b"\n") == 5
    for trial, fraction in enumerate([0.15, 0.35, 0.55, 0.8]):
        part = tmp_path / f"part-{trial}.jsonl"
        p = subprocess.Popen([EXE, *args, "--jsonl", str(part)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(duration * fraction)
        p.send_signal(signal.SIGTERM if trial % 2 else signal.SIGINT)
        p.wait()
        if trial == 3 and part.exists():  # a record cut off mid-line, as a kill during a write leaves it
            with open(part, "ab") as f:
                f.write(b'{"font":"' + str(library).encode() + b'/half')
        r = cli(*args, "--jsonl", str(part), "--resume")
        assert r.returncode == 2, r.stderr
        assert part.read_bytes() == expected, f"trial {trial}"


def test_resume_refuses_a_file_that_is_not_records(library, tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text("hello\n")
    r = cli("info", "--fonts", str(library), "--jsonl", str(bad), "--resume")
    assert r.returncode == 2
    assert "is not a glyphscan record" in r.stderr
    assert bad.read_text() == "hello\n"
