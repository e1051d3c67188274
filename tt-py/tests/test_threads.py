"""The GIL is released while a run integrates: other Python threads go on."""

import threading

import tt


def test_a_python_thread_runs_while_a_simulation_integrates():
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1

    worker = threading.Thread(target=count)
    worker.start()
    try:
        before = counter[0]
        run = tt.simulate(t_end=12.0, dt=0.5)  # tens of milliseconds in Rust
        during = counter[0] - before
    finally:
        stop.set()
        worker.join()
    assert run.completed
    # With the GIL held for the whole run the counter could only move in the
    # few Python steps around the call (a switch interval is 5 ms); released,
    # it counts through the integration.
    assert during > 10_000, during


def test_threads_give_the_same_runs_as_one_at_a_time():
    results = {}

    def simulate(key, mu):
        results[key] = tt.simulate(t_end=2.0, params={"mu": mu})

    threads = [threading.Thread(target=simulate, args=(i, 0.2 + 0.05 * i)) for i in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for i in range(4):
        alone = tt.simulate(t_end=2.0, params={"mu": 0.2 + 0.05 * i})
        assert (results[i].theta == alone.theta).all()
