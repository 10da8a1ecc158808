"""Large evaluations release the GIL: another Python thread keeps running meanwhile."""

import threading
import time

import numpy as np

import brdfx


def test_a_thread_runs_during_a_large_eval():
    m = brdfx.Model("gauss", n=120)
    rng = np.random.default_rng(4)
    l = rng.normal(size=(2_000_000, 3)).astype(np.float32)
    v = rng.normal(size=(2_000_000, 3)).astype(np.float32)
    times = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            times.append(time.perf_counter())

    worker = threading.Thread(target=count)
    worker.start()
    try:
        time.sleep(0.05)
        windows = []
        for _ in range(3):
            start = time.perf_counter()
            m.eval(l, v)
            windows.append((start, time.perf_counter()))
    finally:
        stop.set()
        worker.join()
    # With the GIL held for the whole call the worker could not run while it ran (Python
    # switches threads only between bytecodes), so no timestamp could fall inside the middle
    # of the call; released, the worker runs throughout.
    stamps = np.array(times)
    for start, end in windows:
        assert end - start > 0.005, windows
        middle = (start + 0.2 * (end - start), end - 0.2 * (end - start))
        inside = int(np.count_nonzero((stamps > middle[0]) & (stamps < middle[1])))
        assert inside > 100, (inside, end - start)
