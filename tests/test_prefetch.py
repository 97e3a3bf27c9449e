"""strokefmt.format.prefetch: an iterator run ahead on a thread, in order, its errors raised where they happened."""

import threading

import pytest

from strokefmt.format.prefetch import prefetched


def test_items_come_in_order_from_another_thread():
    seen = []

    def produce():
        for k in range(1000):
            seen.append(threading.current_thread().name)
            yield k

    assert list(prefetched(produce(), depth=3)) == list(range(1000))
    assert set(seen) == {"prefetch"}


def test_an_error_is_raised_after_the_items_before_it():
    def produce():
        yield 1
        yield 2
        raise ValueError("frame 3 is broken")

    got = []
    with pytest.raises(ValueError, match="frame 3 is broken"):
        for item in prefetched(produce()):
            got.append(item)
    assert got == [1, 2]


def test_stopping_early_closes_the_producer_and_its_thread():
    closed = threading.Event()

    def produce():
        try:
            k = 0
            while True:
                yield k
                k += 1
        finally:
            closed.set()

    before = threading.active_count()
    items = prefetched(produce(), depth=2)
    assert [next(items) for _ in range(5)] == [0, 1, 2, 3, 4]
    items.close()
    assert closed.is_set() and threading.active_count() == before


def test_stages_chain():
    squares = prefetched(k * k for k in prefetched(iter(range(50))))
    assert list(squares) == [k * k for k in range(50)]
