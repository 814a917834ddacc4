"""A small JSON-RPC client that drives `python -m gkdsl lsp` over stdio, as an editor does.

Messages are framed with Content-Length headers. A reader thread collects what the
server sends; every wait has a timeout, so a hung server fails a test instead of
hanging it.
"""

from __future__ import annotations

import json
import os
import queue
import subprocess
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

TIMEOUT = 30.0  # seconds for any one answer; generous for a loaded two-core machine

Message = dict[str, Any]


class ServerGone(RuntimeError):
    pass


class LspClient:
    def __init__(self, cwd: Path, env: dict[str, str] | None = None) -> None:
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "gkdsl", "lsp"], cwd=cwd, stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env={**os.environ, **(env or {})})
        self.next_id = 0
        self.inbox: queue.Queue[Message | None] = queue.Queue()
        self.notifications: list[Message] = []
        self.answers: dict[int, Message] = {}
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    # -- the wire -------------------------------------------------------------------
    def _read(self) -> None:
        out = self.proc.stdout
        assert out is not None
        while True:
            headers: dict[str, str] = {}
            while True:
                line = out.readline()
                if not line:
                    self.inbox.put(None)
                    return
                line = line.strip()
                if not line:
                    break
                key, _, value = line.decode("ascii").partition(":")
                headers[key.strip().lower()] = value.strip()
            body = out.read(int(headers["content-length"]))
            self.inbox.put(json.loads(body))

    def _send(self, message: Message) -> None:
        data = json.dumps({"jsonrpc": "2.0", **message}).encode("utf-8")
        stdin = self.proc.stdin
        assert stdin is not None
        stdin.write(b"Content-Length: %d\r\n\r\n" % len(data) + data)
        stdin.flush()

    def _pump(self, timeout: float) -> None:
        """Take one message from the server, answering its own requests."""
        try:
            message = self.inbox.get(timeout=timeout)
        except queue.Empty:
            raise TimeoutError("no message from the server in time") from None
        if message is None:
            err = self.proc.stderr.read().decode() if self.proc.stderr else ""
            raise ServerGone(f"the server stopped: {err[-2000:]}")
        if "method" in message and "id" in message:  # a request to the client
            self._send({"id": message["id"], "result": None})
            self.notifications.append(message)
        elif "method" in message:
            self.notifications.append(message)
        else:
            self.answers[message["id"]] = message

    # -- requests and notifications --------------------------------------------------
    def request(self, method: str, params: Any, timeout: float = TIMEOUT) -> Any:
        answer = self.request_raw(method, params, timeout)
        if "error" in answer:
            raise RuntimeError(f"{method}: {answer['error']}")
        return answer.get("result")

    def request_raw(self, method: str, params: Any, timeout: float = TIMEOUT) -> Message:
        self.next_id += 1
        rid = self.next_id
        self._send({"id": rid, "method": method, "params": params})
        import time

        deadline = time.monotonic() + timeout
        while rid not in self.answers:
            self._pump(max(deadline - time.monotonic(), 0.001))
        return self.answers.pop(rid)

    def notify(self, method: str, params: Any) -> None:
        self._send({"method": method, "params": params})

    def wait_for(self, method: str, match: Callable[[Any], bool] = lambda p: True,
                 timeout: float = TIMEOUT) -> Any:
        """The first notification of ``method`` (from now or already received) that matches;
        it is consumed."""
        import time

        deadline = time.monotonic() + timeout
        while True:
            for i, n in enumerate(self.notifications):
                if n["method"] == method and match(n.get("params")):
                    del self.notifications[i]
                    return n.get("params")
            self._pump(max(deadline - time.monotonic(), 0.001))

    # -- the session -------------------------------------------------------------------
    def initialize(self, root: Path, options: Any = None) -> Any:
        result = self.request("initialize", {
            "processId": os.getpid(), "rootUri": root.resolve().as_uri(),
            "capabilities": {"textDocument": {"hover": {"contentFormat": ["markdown"]}},
                             "workspace": {"codeLens": {"refreshSupport": True}}},
            "initializationOptions": options})
        self.notify("initialized", {})
        return result

    def open(self, path: Path, text: str | None = None, version: int = 1) -> str:
        uri = path.resolve().as_uri()
        self.notify("textDocument/didOpen", {"textDocument": {
            "uri": uri, "languageId": "gk", "version": version,
            "text": path.read_text(encoding="utf-8") if text is None else text}})
        return uri

    def change(self, uri: str, text: str, version: int) -> None:
        self.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                               "contentChanges": [{"text": text}]})

    def diagnostics(self, uri: str, match: Callable[[list[Any]], bool] = lambda d: True,
                    timeout: float = TIMEOUT) -> list[Any]:
        params = self.wait_for("textDocument/publishDiagnostics",
                               lambda p: p["uri"] == uri and match(p["diagnostics"]), timeout)
        return list(params["diagnostics"])

    def close(self) -> None:
        try:
            if self.proc.poll() is None:
                self.request("shutdown", None, timeout=10)
                self.notify("exit", None)
                self.proc.wait(timeout=10)
        except (TimeoutError, ServerGone, BrokenPipeError, OSError,
                subprocess.TimeoutExpired):
            pass
        finally:
            if self.proc.poll() is None:
                self.proc.kill()
                self.proc.wait(timeout=10)
            for stream in (self.proc.stdin, self.proc.stdout, self.proc.stderr):
                if stream is not None:
                    stream.close()
