"""Whole font libraries, one record per font: the same records as `glyphscan compare|lint|info|diff --fonts
... --jsonl FILE` writes, made here one font at a time, or as tasks on a Dask cluster.

    from glyphscan import corpus
    paths = corpus.fonts("/srv/fonts")                     # a folder (searched through) or a list file
    records = corpus.compare(paths, sizes=[8, 16])         # here, one font after another
    from distributed import Client
    with Client("tcp://scheduler:8786") as client:         # or Client(LocalCluster(n_workers=2))
        records = corpus.lint(paths, client=client)        # each font a task on the cluster's workers
    corpus.write_jsonl(records, "lint.jsonl")              # byte for byte what the command line writes

Each record is a dict: font, (new_font,) command, status ("ok" or "error", with error), failed, score,
summary and report (what the command's --json writes for the font). docs/corpus.md describes them, and how
to run a cluster whose workers see the fonts at the same paths (shared storage).
"""
import json as _json

from . import _glyphscan

__all__ = ["fonts", "pairs", "compare", "lint", "info", "diff", "record", "write_jsonl"]


def fonts(folder_or_list):
    """The font files of a folder (through its subfolders) or a list file, in path order, as --fonts finds them."""
    return _glyphscan._corpus_fonts(str(folder_or_list))


def pairs(old_folder, new_folder):
    """Two folders' fonts paired by their path inside each: (old, new) tuples, "" for a side that has none."""
    return _glyphscan._corpus_pairs(str(old_folder), str(new_folder))


def record(command, font, new_font="", options=None):
    """One font's record (a dict): the job each task runs, importable on every worker."""
    return _json.loads(_glyphscan._corpus_record(command, str(font), str(new_font), dict(options or {})))


def _run(command, jobs, options, client):
    if isinstance(jobs, (str, bytes)):
        raise TypeError(f"{jobs!r}: give a list of fonts (corpus.fonts(folder) makes one)")
    jobs = [(str(a), str(b)) for a, b in jobs]
    options = {k: v for k, v in options.items() if v is not None}
    if client is None:
        return [record(command, a, b, options) for a, b in jobs]
    futures = client.map(record, [command] * len(jobs), [a for a, _ in jobs], [b for _, b in jobs], [options] * len(jobs),
                         key=[f"glyphscan-{command}-{i}" for i in range(len(jobs))])
    return client.gather(futures)


def compare(paths, sizes=None, *, max_diff=None, mean_diff=None, truth=False, phases=1, flatten="exact", tolerance=0.1, fill=None,
            hinting="none", freetype_overlap="auto", jobs=1, records="full", client=None):
    """`glyphscan compare --fonts`'s records for `paths`; a font fails when a glyph passes max_diff or mean_diff.
    jobs: threads within each font's task. records="summary": without their reports, as --records summary.
    client: a distributed.Client, or None to run here."""
    return _run("compare", [(p, "") for p in paths], dict(sizes=sizes, max_diff=max_diff, mean_diff=mean_diff, truth=truth, phases=phases,
                                                         flatten=flatten, tolerance=tolerance, fill=fill, hinting=hinting,
                                                         freetype_overlap=freetype_overlap, jobs=jobs, records=records), client)


def lint(paths, *, checks=None, kink_angle=10.0, kink_min=2.0, jobs=1, records="full", client=None):
    """`glyphscan lint --fonts`'s records; a font fails when lint finds an error."""
    if isinstance(checks, str):
        checks = [checks]
    return _run("lint", [(p, "") for p in paths], dict(checks=checks, kink_angle=kink_angle, kink_min=kink_min, jobs=jobs, records=records), client)


def info(paths, *, chars=False, records="full", client=None):
    """`glyphscan info --fonts`'s records."""
    return _run("info", [(p, "") for p in paths], dict(chars=chars, records=records), client)


def diff(font_pairs, sizes=None, *, text=None, word_size=None, max_diff=None, mean_diff=None, hinting="none", old_hinting=None,
         new_hinting=None, records="full", client=None):
    """`glyphscan diff --fonts OLD --fonts NEW`'s records for (old, new) pairs (corpus.pairs makes them)."""
    if isinstance(text, str):
        text = [text]
    return _run("diff", font_pairs, dict(sizes=sizes, text=text, word_size=word_size, max_diff=max_diff, mean_diff=mean_diff,
                                         hinting=hinting, old_hinting=old_hinting, new_hinting=new_hinting, records=records), client)


def write_jsonl(records, path):
    """The records as JSON Lines, as --jsonl writes them (one compact line each)."""
    with open(path, "w", encoding="utf-8") as out:
        for r in records:
            out.write(_json.dumps(r, ensure_ascii=False, separators=(",", ":")) + "\n")
