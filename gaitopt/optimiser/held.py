"""What pycma's ask and tell run inside: one BLAS thread, and Ctrl-C held until done."""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator

from threadpoolctl import ThreadpoolController

__all__ = ["BLAS", "interrupts_held"]

# pycma's linear algebra runs on one BLAS thread: OpenBLAS splits a product by its thread
# count, which changes the last bits of the candidates (and a Dask worker has one thread).
BLAS = ThreadpoolController()


@contextlib.contextmanager
def interrupts_held() -> Iterator[None]:
    """Ctrl-C and SIGTERM (where Python handles them) wait until the block is done, so
    that pycma's ask and tell are never left half done (a no-op outside the main thread);
    BLAS runs on one thread inside."""
    with BLAS.limit(limits=1, user_api="blas"):
        if threading.current_thread() is not threading.main_thread():
            yield
            return
        with _signals_held():
            yield


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    held: list[int] = []
    old = {n: h for n in (signal.SIGINT, signal.SIGTERM)
           if callable(h := signal.getsignal(n))}
    for n in old:
        signal.signal(n, lambda signum, frame: held.append(signum))
    try:
        yield
    finally:
        for n, h in old.items():
            signal.signal(n, h)
        for n in held[:1]:
            old[n](n, None)


