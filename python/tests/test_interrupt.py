"""Ctrl-C: a long call (a stability chart of about an hour) in a child process gets SIGINT and
ends with ``KeyboardInterrupt``, not by finishing. The child reports how long the interrupt
took (printed, not asserted: no timed assertions); the 60 s guard only catches a hang."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

CHILD = r"""
import time, hopf
print("started", flush=True)
try:
    hopf.panel.regions(2, 0.1, p1=(0.0, 400.0, 400), rt=(0.0, 20.0, 400))
    print("finished", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


def test_sigint_raises_keyboard_interrupt_in_a_long_call():
    child = subprocess.Popen([sys.executable, "-c", CHILD], stdout=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True)
    assert child.stdout.readline().strip() == "started"
    time.sleep(1.0)
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    print(f"KeyboardInterrupt {time.monotonic() - sent:.2f} s after SIGINT")
    assert out.strip() == "interrupted"
    assert child.returncode == 0
