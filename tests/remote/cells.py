"""Helpers of the multi-process tests: start a cell process (``tests.remote.worker``), send it
commands, kill it."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[2]
REPLY_TIMEOUT_S = 120


class Cell:
    """One cell process."""

    def __init__(self, **open_args: Any) -> None:
        env = dict(os.environ, PYTHONPATH=str(REPO))
        self.process = subprocess.Popen(
            [sys.executable, "-m", "tests.remote.worker"], cwd=REPO, env=env, text=True,
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        reply = self.ask({"op": "open", **open_args})
        if "error" in reply:
            self.kill()
            raise RuntimeError(f"cell did not open: {reply}")

    def send(self, cmd: dict[str, Any]) -> None:
        assert self.process.stdin is not None
        self.process.stdin.write(json.dumps(cmd) + "\n")
        self.process.stdin.flush()

    def read(self) -> dict[str, Any]:
        assert self.process.stdout is not None
        line = self.process.stdout.readline()
        if not line:
            err = self.process.stderr.read() if self.process.stderr else ""
            raise RuntimeError(f"cell process ended: {err[-2000:]}")
        return dict(json.loads(line))

    def ask(self, cmd: dict[str, Any]) -> dict[str, Any]:
        self.send(cmd)
        return self.read()

    def quit(self) -> None:
        if self.process.poll() is None:
            self.send({"op": "quit"})
            self.process.wait(timeout=REPLY_TIMEOUT_S)
        self._close_pipes()

    def kill(self) -> None:
        """SIGKILL: the process gets no chance to clean up."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGKILL)
            self.process.wait()
        self._close_pipes()

    def _close_pipes(self) -> None:
        for pipe in (self.process.stdin, self.process.stdout, self.process.stderr):
            if pipe is not None:
                pipe.close()
