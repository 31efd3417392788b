"""Independent jobs in spawned worker processes: the one process pool of ``collect`` and
``reproduce`` (campaigns use Ray)."""

import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor, as_completed


def _one_thread():
    os.environ["EBNN_DRAKE_THREADS"] = "1"


def _timed(function, kwargs):
    started = time.perf_counter()
    return function(**kwargs), time.perf_counter() - started


def in_parallel(function, calls, workers=1):
    """Calls ``function(**kwargs)`` for each dict of ``calls``; yields (index of the call, its
    result, the seconds it took) as each finishes. In this process when ``workers`` is 1 (or
    there is one call), else in that many spawned processes (not forked: Drake and torch hold
    threads), each with one inference thread (EBNN_DRAKE_THREADS=1: two jobs with 2 threads
    each on 2 cores are slower than one). An exception in a call is raised here; the calls
    not yet started are cancelled."""
    if workers <= 1 or len(calls) <= 1:
        for index, kwargs in enumerate(calls):
            yield index, *_timed(function, kwargs)
        return
    pool = ProcessPoolExecutor(min(workers, len(calls)), mp_context=multiprocessing.get_context("spawn"),
                               initializer=_one_thread)
    try:
        futures = {pool.submit(_timed, function, kwargs): i for i, kwargs in enumerate(calls)}
        for future in as_completed(futures):
            yield futures[future], *future.result()
    finally:
        pool.shutdown(cancel_futures=True)
