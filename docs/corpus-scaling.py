"""The local scaling of glyphscan.corpus in docs/corpus.md: one job over a folder of fonts, here on one thread
and on two, then on a Dask LocalCluster of one worker process and of two (each with one thread), the
records checked equal each time. Prints the times as JSON.

Usage: PYTHONPATH=build/python /usr/bin/python3 docs/corpus-scaling.py FOLDER [lint|compare]
"""
import json
import sys
import time

from distributed import Client, LocalCluster

from glyphscan import corpus


def timed(run):
    started = time.monotonic()
    records = run()
    return time.monotonic() - started, records


if __name__ == "__main__":
    folder, job = sys.argv[1], (sys.argv[2] if len(sys.argv) > 2 else "lint")
    paths = corpus.fonts(folder)
    run = {"lint": lambda **kw: corpus.lint(paths, **kw), "compare": lambda **kw: corpus.compare(paths, sizes=[8, 16], **kw)}[job]
    times = {"fonts": len(paths), "job": job}
    times["here, 1 thread"], expected = timed(run)
    times["here, 2 threads"], records = timed(lambda: run(jobs=2))
    assert records == expected
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
            client.submit(sum, [0]).result()  # the workers up before the clock starts
            times[f"cluster, {workers} worker{'s' if workers > 1 else ''}"], records = timed(lambda: run(client=client))
            assert records == expected
    print(json.dumps({k: round(v, 1) if isinstance(v, float) else v for k, v in times.items()}))
