"""Running an iterator ahead on a thread of its own, so that the stages of a pipeline (decoding a video,
measuring its flow, painting it) overlap on different cores: the heavy work of each stage (numpy, scipy,
the compiled kernels, FFmpeg) lets go of the GIL."""

from __future__ import annotations

import queue
import threading
from typing import Iterable, Iterator, TypeVar

T = TypeVar("T")

_DONE = object()


class _Raised:
    def __init__(self, exc: BaseException):
        self.exc = exc


def prefetched(items: Iterable[T], depth: int = 2) -> Iterator[T]:
    """The items of ``items``, in order, produced by a thread of its own up to ``depth`` ahead.

    An exception the producer raises is raised here, in the consumer, at the place in the sequence where
    it happened.  Closing the generator early (a ``break``, an error downstream) stops the producer after
    its current item.

    Examples
    --------
    >>> list(prefetched(x * x for x in range(5)))
    [0, 1, 4, 9, 16]
    """
    slots: queue.Queue = queue.Queue(maxsize=max(1, depth))
    stop = threading.Event()

    source = iter(items)

    def produce():
        try:
            for item in source:
                if not _offer(slots, item, stop):
                    return
        except BaseException as exc:  # handed to the consumer, which raises it
            _offer(slots, _Raised(exc), stop)
            return
        finally:
            close = getattr(source, "close", None)
            if close is not None:
                close()  # (a generator's files and decoders, closed on the thread that ran it)
        _offer(slots, _DONE, stop)

    worker = threading.Thread(target=produce, name="prefetch", daemon=True)
    worker.start()
    try:
        while True:
            item = slots.get()
            if item is _DONE:
                return
            if isinstance(item, _Raised):
                raise item.exc
            yield item
    finally:
        stop.set()
        worker.join()


def _offer(slots: queue.Queue, item, stop: threading.Event) -> bool:
    """Put ``item`` in the queue unless the consumer has stopped; whether it went in."""
    while not stop.is_set():
        try:
            slots.put(item, timeout=0.1)
            return True
        except queue.Full:
            continue
    return False
