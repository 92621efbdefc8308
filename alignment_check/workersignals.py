"""A batch's worker processes and the signals that end a batch: Ctrl-C, SIGTERM and SIGHUP held
back while a worker is forked (:class:`signals_held`), and a worker that ends with its parent,
even one killed by SIGKILL (:func:`die_with_parent`)."""

from __future__ import annotations

import os
import time


#: what ends a batch (Ctrl-C reaches the workers too: the terminal signals the whole group)
_ENDING = ("SIGINT", "SIGTERM", "SIGHUP")


class signals_held:
    """Ctrl-C, SIGTERM and SIGHUP held back while a worker is forked: one arriving in the fork
    (the interpreter's at-fork hooks run before the worker ignores it) printed a traceback from
    the new worker. The worker inherits them blocked and unblocks them once it ignores them
    (:func:`die_with_parent`); the parent gets a held one as the block ends."""

    def __enter__(self):
        import signal

        self._held = {getattr(signal, n) for n in _ENDING if hasattr(signal, n)}
        self._old = (signal.pthread_sigmask(signal.SIG_BLOCK, self._held)
                     if hasattr(signal, "pthread_sigmask") else None)
        return self

    def __exit__(self, *exc) -> None:
        import signal

        if self._old is not None:
            signal.pthread_sigmask(signal.SIG_SETMASK, self._old)


def before_fork() -> None:
    """In the parent, before its workers fork: what :func:`die_with_parent` loads (``ctypes``,
    about 10 M instructions), loaded once here rather than in every worker."""
    import sys

    if sys.platform.startswith("linux"):
        import ctypes

        ctypes.CDLL(None, use_errno=True)


def die_with_parent(parent: int) -> None:
    """In a worker: end when the parent ends, even by SIGKILL (Linux: the kernel's parent-death
    signal; elsewhere a thread watching the parent), so that no worker is ever orphaned."""
    import signal
    import sys

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C: the parent ends the workers
    for name in ("SIGTERM", "SIGHUP"):  # not the parent's handlers (forked): plain ends
        if hasattr(signal, name):
            signal.signal(getattr(signal, name), signal.SIG_DFL)
    if hasattr(signal, "pthread_sigmask"):  # held while forking (signals_held): now as set above
        signal.pthread_sigmask(signal.SIG_UNBLOCK,
                               {getattr(signal, n) for n in _ENDING if hasattr(signal, n)})
    if sys.platform.startswith("linux"):
        import ctypes

        PR_SET_PDEATHSIG = 1
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    else:
        import threading

        def watch():
            while os.getppid() == parent:
                time.sleep(0.5)
            os._exit(1)
        threading.Thread(target=watch, daemon=True).start()
    if os.getppid() != parent:  # the parent went before the signal was armed
        os._exit(1)
