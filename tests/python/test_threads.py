"""simulate in a pool of threads: the same results as one after another, and the GIL is free
while the core runs (Python in another thread goes on meanwhile)."""
import concurrent.futures
import threading
import time

import mapcomm
from conftest import EARTH, MARS, assert_same_run


def test_a_thread_pool_gives_the_sequential_results():
    earth = mapcomm.load_scenario(EARTH)  # one scenario shared by every thread
    jobs = [(f, s) for s in (1, 2) for f in mapcomm.FRAMEWORKS]
    sequential = [mapcomm.simulate(earth, framework=f, seed=s) for f, s in jobs]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(lambda job: mapcomm.simulate(earth, framework=job[0], seed=job[1]), jobs))
    for a, b in zip(sequential, parallel):
        assert_same_run(a, b)


def test_python_runs_in_another_thread_while_simulate_runs():
    mars = mapcomm.load_scenario(MARS)
    span = {}

    def run():
        span["start"] = time.perf_counter()
        mapcomm.simulate(mars, framework="as", seed=1)
        span["end"] = time.perf_counter()

    worker = threading.Thread(target=run)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    # With the GIL held through the run this thread could not run at all in its middle half.
    start, end = span["start"], span["end"]
    middle = [t for t in ticks if start + (end - start) / 4 < t < end - (end - start) / 4]
    assert len(middle) > 100, f"{len(middle)} iterations of this thread in the middle of a {end - start:.2f} s run"


def test_a_mission_steps_without_the_gil():
    mars = mapcomm.load_scenario(MARS)
    m = mapcomm.Mission(mars, framework="fi", seed=1)
    done = threading.Event()
    refused = []

    def steps():
        try:
            for _ in range(60):
                m.step()
        finally:
            done.set()

    worker = threading.Thread(target=steps)
    worker.start()
    while not done.is_set():  # while a step runs, this thread runs too, and is refused the Mission
        try:
            m.step_index
        except RuntimeError as e:
            refused.append(str(e))
    worker.join()
    assert refused and refused[0] == "this Mission is running a step in another thread"
    assert m.step_index == 60
