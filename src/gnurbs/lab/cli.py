"""``gnurbs lab [FILE] [--host 127.0.0.1] [--port 0] [--open]``: start the lab.

Once the server accepts connections it prints exactly one line on stdout,
``gnurbs lab: http://127.0.0.1:PORT/?token=TOKEN``; everything else (restored
autosaves, warnings, logs) goes to stderr. SIGINT and SIGTERM stop it cleanly
(exit status 0).

>>> import argparse
>>> sub = argparse.ArgumentParser().add_subparsers()
>>> p = add_parser(sub)
>>> a = p.parse_args(["curve.json", "--port", "0"])
>>> a.file.name, a.host, a.port, a.open
('curve.json', '127.0.0.1', 0, False)
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
import secrets
import signal
import socket
import sys
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

__all__ = ["add_parser", "run", "LOCAL_HOSTS"]

LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Declare ``gnurbs lab`` on an argparse subparsers object.

    Parameters
    ----------
    subparsers : argparse subparsers action
        What :meth:`argparse.ArgumentParser.add_subparsers` returns.

    Returns
    -------
    argparse.ArgumentParser
        The ``lab`` parser: ``FILE`` (optional, a :class:`~pathlib.Path`), ``--host``
        (default ``127.0.0.1``), ``--port`` (default 0: a free port), ``--open``; its
        default ``run`` is :func:`run`.
    """
    p = subparsers.add_parser(
        "lab",
        help="the GNURBS Lab in the browser: edit a curve beside its exact NURBS",
        description="Start a local web server with the GNURBS Lab page and print its URL "
        "(with the access token) on stdout. Without FILE an example is edited; with FILE "
        "(gnurbs JSON) that file is edited and written on save. Edits are autosaved "
        "beside FILE and restored after a crash.",
    )
    p.add_argument("file", nargs="?", type=Path, metavar="FILE", help="gnurbs JSON file")
    p.add_argument("--host", default="127.0.0.1", help="interface to bind (default 127.0.0.1)")
    p.add_argument("--port", type=int, default=0, help="port (default 0: a free port)")
    p.add_argument("--open", action="store_true", help="open the page in a web browser")
    p.set_defaults(run=run)
    return p


def _socket(host: str, port: int) -> socket.socket:
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    # IPPROTO_TCP, not 0: asyncio sets TCP_NODELAY only on sockets whose proto says TCP; without
    # it Nagle holds the end of each reply behind the previous message's delayed ACK
    sock = socket.socket(family, socket.SOCK_STREAM, socket.IPPROTO_TCP)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.bind((host, port))
    return sock


def _url(host: str, port: int, token: str) -> str:
    shown = "127.0.0.1" if host in ("0.0.0.0", "::", "") else host
    shown = f"[{shown}]" if ":" in shown else shown
    return f"http://{shown}:{port}/?token={token}"


def _server_class() -> Any:
    import uvicorn

    class Server(uvicorn.Server):
        """uvicorn's server, printing the URL once it listens; signals end it with status 0."""

        url = ""
        open_browser = False

        async def startup(self, sockets: Any = None) -> None:
            await super().startup(sockets=sockets)
            if self.should_exit:
                return
            print(f"gnurbs lab: {self.url}", flush=True)
            if self.open_browser:
                import webbrowser

                webbrowser.open(self.url)

        @contextlib.contextmanager
        def capture_signals(self) -> Iterator[None]:
            sigs = (signal.SIGINT, signal.SIGTERM)
            old = {s: signal.signal(s, self.handle_exit) for s in sigs}
            try:
                yield
            finally:
                for s, handler in old.items():
                    signal.signal(s, handler)

    return Server


def _require_server() -> None:
    """The lab's optional dependencies, or an error saying how to get them."""
    import importlib.util

    from .._errors import OperationError

    missing = [m for m in ("starlette", "uvicorn", "websockets") if not importlib.util.find_spec(m)]
    if missing:
        raise OperationError(f"gnurbs lab needs {', '.join(missing)}: pip install 'gnurbs[lab]'")


def run(args: argparse.Namespace) -> int:
    """Serve the lab until SIGINT/SIGTERM; returns the exit status.

    Opens the document (:meth:`gnurbs.lab.document.Document.open`, its messages on stderr),
    computes its scene once (the kernels compile before the page asks), turns the persistent
    compilation cache on, binds the socket, prints the URL line on stdout once the server
    listens and serves with the background compilation on.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed ``gnurbs lab`` arguments (:func:`add_parser`): ``file`` (a
        :class:`~pathlib.Path` or None), ``host`` (str), ``port`` (int), ``open`` (bool).

    Returns
    -------
    int
        0: SIGINT and SIGTERM end the server normally. When a daemon thread (a background
        compilation) is still alive at the end, the process leaves by ``os._exit(0)``
        instead of returning.

    Raises
    ------
    ParameterError
        When ``args.port`` is outside ``[0, 65535]``.
    OperationError
        When starlette, uvicorn or websockets is missing (``pip install 'gnurbs[lab]'``).
    """
    if not 0 <= args.port <= 65535:
        from .._errors import ParameterError

        raise ParameterError(f"--port must be in [0, 65535] (0: a free port): got {args.port}")
    _require_server()
    import uvicorn

    from .document import Document
    from .scene import scene
    from .server import create_app

    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("gnurbs lab: %(levelname)s: %(message)s"))
    for name in ("gnurbs.lab", "uvicorn", "uvicorn.error"):
        logging.getLogger(name).addHandler(handler)
        logging.getLogger(name).setLevel(logging.WARNING)
    if args.host not in LOCAL_HOSTS:
        print(
            f"gnurbs lab: warning: listening on {args.host}, not only on this machine "
            "(anyone with the token can edit the document)",
            file=sys.stderr,
        )
    doc = Document.open(args.file)
    for message in doc.messages:
        print(f"gnurbs lab: {message}", file=sys.stderr)
    scene(doc.geometry)  # compiles (or loads) the kernels before the page asks
    from .._config import enable_compilation_cache

    # the background compilation (gnurbs.lab.warmup) runs in a process of its own that leaves
    # its executables in JAX's persistent cache; the server loads them from there
    enable_compilation_cache()
    import gc

    # the ~200,000 objects of the imports (jax, numba, starlette) never become garbage: keep the
    # cyclic collector from scanning them (a full collection of them took about 0.1 s of CPU on
    # the event loop, mid-drag, whenever one came due)
    gc.freeze()
    sock = _socket(args.host, args.port)
    port = sock.getsockname()[1]
    token = secrets.token_urlsafe(24)
    from .server import allowed_hosts

    app = create_app(doc, token=token, hosts=allowed_hosts(args.host, port), warmup=True)
    config = uvicorn.Config(
        app,
        log_config=None,
        log_level="warning",
        access_log=False,
        lifespan="off",
        ws="websockets-sansio",
        ws_max_size=16 * 1024 * 1024,
        # loopback: compressing each ~70 KB scene cost more than sending it (measured 43 vs 28 ms
        # per round trip, benchmarks/bench_lab.py)
        ws_per_message_deflate=False,
        timeout_graceful_shutdown=2,
    )
    server = _server_class()(config)
    server.url, server.open_browser = _url(args.host, port, token), args.open
    server.run(sockets=[sock])
    app.app.state.lab.live.close()  # app is the Guard around the Starlette application
    if any(t.daemon and t.is_alive() for t in threading.enumerate()):
        # a background compilation (XLA) still running in a daemon thread would abort the
        # interpreter's shutdown (SIGABRT): the work is only a cache warm-up, so leave now
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(0)
    return 0
