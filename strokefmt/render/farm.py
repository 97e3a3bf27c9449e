"""Rendering across processes or machines with dask.distributed.

Work is cut in tasks that each render whole frames, or row bands of one
huge image (the --region machinery: a band equals those rows of the whole
render), and the results come back to the client in order, which encodes
them exactly as a local render would: the bytes are the same.  A task that
fails is retried (``retries``) and then reported by the name of its frame or
band.  The painting travels as stroke-file bytes, so workers need no shared
file system.
"""

from __future__ import annotations

import numpy as np

from strokefmt.format.errors import StrokeError


def render_window(data, full_w: int, full_h: int, window, options) -> np.ndarray:
    """Premultiplied RGBA of ``window`` (x0, y0, w, h; None: all) of the painting ``data`` (a Painting, or
    its stroke-file bytes as the farm sends them)."""
    from strokefmt.format.painting import Painting
    from strokefmt.format.stream import decode
    from strokefmt.render.compose import render_bands

    painting = data if isinstance(data, Painting) else Painting(*decode(data))
    w, h = (full_w, full_h) if window is None else window[2:]
    parts = []

    def write_rows(y, rows):
        parts.append((y, rows))

    render_bands(painting, full_w, full_h, write_rows, options, band_rows=max(h, 1), window=window)
    if len(parts) == 1 and parts[0][0] == 0 and parts[0][1].shape[:2] == (h, w):
        return parts[0][1]  # the one band is the window: no copy of a whole frame
    out = np.empty((h, w, 4), np.float32)
    for y, rows in parts:
        out[y:y + rows.shape[0]] = rows
    return out


class Farm:
    """A dask.distributed client: a scheduler at ``address``, or a LocalCluster of ``workers`` processes."""

    def __init__(self, address: str | None = None, workers: int | None = None, retries: int = 2):
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            raise StrokeError("usage", "the render farm needs dask.distributed: pip install 'strokefmt[farm]'") \
                from None
        self.retries = retries
        self.cluster = None
        if address is not None:
            try:
                self.client = Client(address, timeout="5s")
            except (OSError, TimeoutError) as exc:
                raise StrokeError("io", f"cannot reach the dask scheduler at {address}: {exc}") from None
        else:
            self.cluster = LocalCluster(n_workers=workers or 2, threads_per_worker=1, processes=True,
                                        dashboard_address=None, silence_logs=50)
            self.client = Client(self.cluster)
        self.workers = max(1, len(self.client.scheduler_info().get("workers", {})) or (workers or 1))

    def map_ordered(self, func, tasks, names):
        """Run ``func(*task)`` for each task, yielding results in order, a few tasks ahead."""
        from dask.distributed import wait

        ahead = 2 * self.workers
        pending = []
        tasks = list(tasks)
        nxt = 0
        for i in range(len(tasks)):
            while nxt < len(tasks) and len(pending) < ahead:
                pending.append(self.client.submit(func, *tasks[nxt], retries=self.retries, pure=False))
                nxt += 1
            future = pending.pop(0)
            wait([future])
            if future.status != "finished":
                exc = future.exception()
                for f in pending:
                    f.cancel()
                raise StrokeError("io", f"failed on the farm after {self.retries} retries: {exc}", names[i])
            yield future.result()

    def close(self):
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
