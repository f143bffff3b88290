"""Ctrl-C that cannot be lost: a mark beside the KeyboardInterrupt.

Python raises KeyboardInterrupt in whatever Python code runs when SIGINT arrives. During a
figure that can be a garbage-collector callback (a weakref's ``remove``), where the exception
is printed as "Exception ignored" and dropped: a build interrupted there ran on to its end,
printed that traceback and exited 0. :func:`catch_ctrl_c` makes Ctrl-C raise as before *and*
leave a mark, which the build checks after each figure, so it stops after the figure in hand
(written whole, atomically), and keeps the dropped exception's traceback off the terminal.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading


@contextlib.contextmanager
def catch_ctrl_c():
    """Within the block, Ctrl-C raises KeyboardInterrupt and appends to the list yielded.

    Off the main thread, where Python cannot handle signals, the list stays empty and Ctrl-C
    keeps its usual behaviour.
    """
    marks: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield marks
        return

    def on_ctrl_c(signum, frame):
        marks.append(signum)
        raise KeyboardInterrupt

    def unraisable(info):  # the dropped Ctrl-C is marked: no "Exception ignored" traceback
        if not (marks and isinstance(info.exc_value, KeyboardInterrupt)):
            hook(info)

    hook = sys.unraisablehook
    previous = signal.signal(signal.SIGINT, on_ctrl_c)
    sys.unraisablehook = unraisable
    try:
        yield marks
    finally:
        signal.signal(signal.SIGINT, previous)
        sys.unraisablehook = hook
