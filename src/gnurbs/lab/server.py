"""The lab's ASGI application (Starlette) and its security guard.

Routes (the contract is documented in ``docs/lab.md``)::

    GET  /                      the page (token required, as everywhere)
    GET  /static/NAME           the built bundle (a fixed list of files, no paths)
    GET  /api/document          the geometry as gnurbs JSON
    PUT  /api/document          replace it (one undo step; 400 {"error"} when invalid)
    GET  /api/equivalent        the exact equivalent NURBS as gnurbs JSON
    GET  /api/export            [geometry, equivalent NURBS] as a gnurbs JSON collection
    GET  /api/scene             what the page draws (query: deboor=T)
    POST /api/op                {"op", "args", "view"}: one edit (see .operations)
    POST /api/undo | /api/redo | /api/save
    POST /api/sculpt            {"op": "move_point" | "minimize" | ...}: a sculpting job (see
                                .sculpting); answers {"job": ID}; its result is one undo step
    GET  /api/jobs/ID, POST /api/jobs/ID/stop    background jobs (live sculpting)
    POST /api/jobs/ID/pause | /resume            hold / go on (live jobs)
    GET  /api/pick?u=U&v=V      the point, normal, K and H at (u, v) (a curve: u only)
    GET  /api/live              the background compilation and the live session's state
    WS   /ws                    the page's channel: the same messages as /api/op

:class:`Guard` checks every request and WebSocket before the application sees
it: the Host header must name the server (DNS rebinding), an Origin header must
be the server's own, the token must be given (query ``token=`` or header
``X-Gnurbs-Token``) and bodies over 8 MiB get 413.
"""

from __future__ import annotations

import asyncio
import hmac
import logging
from collections.abc import Awaitable, Callable
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import JSONResponse, Response
from starlette.routing import Route, WebSocketRoute
from starlette.websockets import WebSocket, WebSocketDisconnect

from .. import io as _io
from .._errors import GnurbsError
from ..core.curve import Curve
from . import live as _live
from . import sculpting
from .document import Document
from .examples import EXAMPLES
from .jobs import Job, Jobs
from .operations import OPERATIONS, Edit
from .protocol import MAX_MESSAGE_BYTES, ProtocolError, TooLarge, loads, parse_message
from .scene import parse_view, pick, scene

__all__ = ["Guard", "create_app", "allowed_hosts", "STATIC_DIR"]

STATIC_DIR = Path(__file__).parent / "static"
INLINE_MAX_CTRL = 200  # curves up to this size are edited on the event loop (milliseconds)
log = logging.getLogger("gnurbs.lab")
_STATIC_TYPES = {
    ".js": "text/javascript; charset=utf-8",
    ".css": "text/css; charset=utf-8",
    ".html": "text/html; charset=utf-8",
    ".png": "image/png",
}
_CSP = (
    "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; "
    "connect-src 'self'; script-src 'self'; object-src 'none'; base-uri 'none'; "
    "frame-ancestors 'none'"
)


def allowed_hosts(host: str, port: int) -> set[str]:
    """Host header values accepted for a server bound to ``host:port``.

    Parameters
    ----------
    host : str
        The interface the server is bound to (``--host``).
    port : int
        The port it listens on.

    Returns
    -------
    set of str
        ``127.0.0.1:PORT``, ``localhost:PORT``, ``[::1]:PORT`` and, unless ``host`` is a
        wildcard (``0.0.0.0``, ``::`` or empty), ``host:PORT`` (``[host]:PORT`` for an IPv6
        address).
    """
    names = {"127.0.0.1", "localhost", "[::1]"}
    if host not in ("0.0.0.0", "::", ""):
        names.add(f"[{host}]" if ":" in host else host)
    return {f"{h}:{port}" for h in names}


class Guard:
    """ASGI middleware: Host, Origin, token and body-size checks (403/401/413).

    An HTTP request refused gets ``{"error": message}`` with the status; a WebSocket refused
    is closed with code 1008 and the message as its reason. Other ASGI scopes (lifespan)
    pass through unchecked.

    Parameters
    ----------
    app : ASGI application
        The application guarded (the Starlette application of :func:`create_app`).
    token : str
        The access token (query ``token=`` or header ``X-Gnurbs-Token``; else 401).
    hosts : set of str
        The accepted Host header values (else 403); an Origin header, when present, must be
        ``http://`` + one of them (else 403).
    max_bytes : int
        The largest ``Content-Length`` of an HTTP request (else 413, as for a length that
        is not a number).
    """

    def __init__(self, app: Any, *, token: str, hosts: set[str], max_bytes: int) -> None:
        self.app, self.token, self.hosts, self.max_bytes = app, token.encode(), hosts, max_bytes
        self.origins = {f"http://{h}" for h in hosts}

    def _refusal(self, scope: dict[str, Any]) -> tuple[int, str] | None:
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        host = headers.get("host", "")
        if host not in self.hosts:
            return 403, f"Host {host!r} is not this server (DNS rebinding protection)"
        origin = headers.get("origin")
        if origin is not None and origin not in self.origins:
            return 403, f"Origin {origin!r} is foreign: requests must come from the lab page"
        query = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        given = (query.get("token") or [headers.get("x-gnurbs-token", "")])[0]
        if not hmac.compare_digest(given.encode("utf-8", "replace"), self.token):
            return 401, "missing or wrong token (query token= or header X-Gnurbs-Token)"
        length = headers.get("content-length", "0")
        if scope["type"] == "http" and (not length.isdigit() or int(length) > self.max_bytes):
            return 413, f"request body over the limit of {self.max_bytes} bytes (8 MiB)"
        return None

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] not in ("http", "websocket"):
            return await self.app(scope, receive, send)
        refusal = self._refusal(scope)
        if refusal is None:
            return await self.app(scope, receive, send)
        status, message = refusal
        log.warning("refused %s %s: %s", scope["type"], scope.get("path"), message)
        if scope["type"] == "websocket":
            await receive()
            await send({"type": "websocket.close", "code": 1008, "reason": message[:120]})
            return
        await JSONResponse({"error": message}, status_code=status)(scope, receive, send)


def _dumps(message: dict[str, Any]) -> str:
    """One WebSocket reply as JSON text: orjson, the same text as ``json.dumps`` gives for finite
    floats (shortest round-trip repr) in about a tenth of its time for a drag step's scene."""
    import orjson

    return orjson.dumps(message, option=orjson.OPT_SERIALIZE_NUMPY).decode()


def _error(exc: Exception) -> JSONResponse:
    status = 413 if isinstance(exc, TooLarge) else 400
    return JSONResponse({"error": str(exc)}, status_code=status)


async def _body(request: Request) -> bytes:
    chunks, size = [], 0
    async for chunk in request.stream():
        size += len(chunk)
        if size > MAX_MESSAGE_BYTES:
            raise TooLarge(f"request body over the limit of {MAX_MESSAGE_BYTES} bytes (8 MiB)")
        chunks.append(chunk)
    return b"".join(chunks)


class _Lab:
    """The handlers, bound to one document, its jobs and its WebSockets."""

    def __init__(self, doc: Document, *, token: str, static_dir: Path, warmup: bool) -> None:
        self.doc, self.token, self.jobs = doc, token, Jobs()
        self._sculpt_job: Any = None
        self._live_jobs: set[str] = set()
        self._frame_busy = False
        self._frame_held: dict[str, Any] | None = None
        self.samples: Any = None  # the last fit's samples (their distances join curve scenes)
        self.sockets: set[WebSocket] = set()
        self.loop: asyncio.AbstractEventLoop | None = None
        names = [p for p in static_dir.iterdir() if p.is_file()] if static_dir.is_dir() else []
        self.static = {p.name: p.read_bytes() for p in names}
        self.live = _live.Live(doc, self._emit, self._frame_scene)
        self.warmup = warmup
        doc.subscribe(self._changed)
        if warmup:
            self.live.warmup()

    # ---------------------------------------------------------------- helpers

    def _changed(self, version: int) -> None:
        self._emit({"type": "changed", "version": version})
        if self.warmup:
            self.live.warmup()  # a document of a new shape: compile its drag in the background

    def _emit(self, message: dict[str, Any]) -> None:
        """Send ``message`` to every page (from any thread). A sculpting frame that comes while
        the previous one is still being sent waits, and a newer one replaces it (its ``stats``
        carried over): frames never queue up behind a slow page."""
        if self.loop is not None and self.sockets:
            self.loop.call_soon_threadsafe(self._send_now, message)

    def _send_now(self, message: dict[str, Any]) -> None:  # on the event loop
        if message.get("type") != "frame":
            asyncio.ensure_future(self._broadcast(_dumps(message)))
            return
        held = self._frame_held
        if held is not None:
            message = {**message, "stats": held["stats"] + message["stats"]}
        self._frame_held = message
        if not self._frame_busy:
            asyncio.ensure_future(self._send_frames())

    async def _send_frames(self) -> None:
        self._frame_busy = True
        try:
            while self._frame_held is not None:
                message, self._frame_held = self._frame_held, None
                await self._broadcast(_dumps(message))  # orjson: nan -> null, 10x json's speed
        finally:
            self._frame_busy = False

    async def _broadcast(self, text: str) -> None:
        for ws in list(self.sockets):
            try:
                await ws.send_text(text)
            except Exception:  # a closing socket: drop it
                self.sockets.discard(ws)

    def _scene(self, geometry: Any, view: dict[str, Any], frame: bool = False) -> dict[str, Any]:
        out = scene(geometry, view=view, arrays=frame, curvatures=not frame)
        pts = self.samples
        if pts is not None and isinstance(geometry, Curve) and pts.shape[1] == geometry.dim:
            out["samples"] = sculpting.sample_distances(geometry, pts)
        return out

    def _frame_scene(self, geometry: Any, view: dict[str, Any]) -> dict[str, Any]:
        """A streamed frame's scene: arrays (:func:`_dumps` writes the same text), without the
        curvature grids (the page draws the ``colour`` values)."""
        return self._scene(geometry, view, frame=True)

    def _scene_reply(self, view: dict[str, Any]) -> dict[str, Any]:
        geometry, history = self.doc.snapshot()
        return {"scene": self._scene(geometry, view), **history}

    def _op(self, op: str, args: Any, view: Any) -> dict[str, Any]:
        view = parse_view(view)
        if op == "scene":
            return {"ok": True, "note": "", **self._scene_reply(view)}
        if op in ("undo", "redo"):
            done = self.doc.undo() if op == "undo" else self.doc.redo()
            note = "" if done else f"nothing to {op}"
            return {"ok": True, "done": done, "note": note, **self._scene_reply(view)}
        if op == "save":
            return {"ok": True, "note": f"saved {self.doc.save()}", **self._scene_reply(view)}
        edit = self.doc.apply(op, args)
        if op in ("load_example", "replace", "new_curve"):
            self.samples = None
        return {"ok": True, "note": edit.note, **self._scene_reply(view)}

    def _small(self) -> bool:
        g = self.doc.geometry
        return isinstance(g, Curve) and g.n_ctrl <= INLINE_MAX_CTRL

    # ---------------------------------------------------------------- HTTP

    async def index(self) -> Response:
        """``GET /``: the page.

        Returns
        -------
        starlette.responses.Response
            200, ``text/html``: the bundle's ``index.html`` with the access token written in
            place of ``__GNURBS_TOKEN__`` (a bare page titled "GNURBS Lab" when the bundle
            has none), with a ``Content-Security-Policy`` (scripts and connections from this
            server only) and ``Cache-Control: no-store``.
        """
        html = self.static.get("index.html", b"<!doctype html><title>GNURBS Lab</title>")
        html = html.replace(b"__GNURBS_TOKEN__", self.token.encode())
        headers = {"Content-Security-Policy": _CSP, "Cache-Control": "no-store"}
        return Response(html, media_type="text/html; charset=utf-8", headers=headers)

    async def static_file(self, request: Request) -> Response:
        """``GET /static/NAME``: a file of the built bundle.

        The files are those directly in ``static_dir``, read once when the application was
        built; ``NAME`` is looked up by name (no path reaches the disk).

        Parameters
        ----------
        request : starlette.requests.Request
            Its path parameter ``name``.

        Returns
        -------
        starlette.responses.Response
            200 with the file's bytes, typed by suffix (``.js``, ``.css``, ``.html``,
            ``.png``; ``application/octet-stream`` otherwise), ``Cache-Control: no-store``;
            404 ``{"error": "no static file 'NAME'"}`` for an unknown name and for
            ``index.html`` (served at ``/`` only, with the token).
        """
        name = request.path_params["name"]
        data = self.static.get(name)
        if data is None or name == "index.html":
            return JSONResponse({"error": f"no static file {name!r}"}, status_code=404)
        media = _STATIC_TYPES.get(Path(name).suffix, "application/octet-stream")
        return Response(data, media_type=media, headers={"Cache-Control": "no-store"})

    async def get_document(self) -> Response:
        """``GET /api/document``: the geometry as gnurbs JSON.

        Returns
        -------
        starlette.responses.Response
            200, ``application/json``: :meth:`gnurbs.lab.document.Document.dumps`.
        """
        return Response(self.doc.dumps(), media_type="application/json")

    async def put_document(self, request: Request) -> Response:
        """``PUT /api/document``: replace the geometry (one undo step).

        Parameters
        ----------
        request : starlette.requests.Request
            Its body: a gnurbs JSON document (an object) holding one curve or one surface
            within the lab's limits, applied as the ``replace`` operation in a worker thread.

        Returns
        -------
        starlette.responses.JSONResponse
            200 ``{"ok": true, "note", "undo", "redo", "version"}``; 400 ``{"error":
            message}`` when the body is not strict JSON, not a JSON object, not a valid
            gnurbs document, a collection or over the limits (nothing changes); 413
            ``{"error"}`` for a body over :data:`~gnurbs.lab.protocol.MAX_MESSAGE_BYTES`.
        """
        try:
            body = await _body(request)
            doc = loads(body)
            edit = await run_in_threadpool(self.doc.apply, "replace", {"document": doc})
        except (GnurbsError, RecursionError) as exc:
            return _error(exc)
        return JSONResponse({"ok": True, "note": edit.note, **self.doc.history()})

    async def equivalent(self) -> Response:
        """``GET /api/equivalent``: the exact equivalent NURBS as gnurbs JSON.

        Returns
        -------
        starlette.responses.Response
            200, ``application/json``: the geometry's ``to_nurbs()``, computed in a worker
            thread.
        """
        geometry = self.doc.geometry
        text = await run_in_threadpool(lambda: _io.dumps(geometry.to_nurbs()))
        return Response(text, media_type="application/json")

    async def export(self) -> Response:
        """``GET /api/export``: ``[geometry, equivalent NURBS]`` as a download.

        Returns
        -------
        starlette.responses.Response
            200, ``application/json``: the gnurbs JSON collection of the geometry and its
            ``to_nurbs()`` (computed in a worker thread), with
            ``Content-Disposition: attachment; filename="gnurbs-lab.json"``.
        """
        geometry = self.doc.geometry
        text = await run_in_threadpool(lambda: _io.dumps([geometry, geometry.to_nurbs()]))
        return Response(
            text,
            media_type="application/json",
            headers={"Content-Disposition": 'attachment; filename="gnurbs-lab.json"'},
        )

    async def get_scene(self, request: Request) -> Response:
        """``GET /api/scene[?deboor=T]``: what the page draws.

        Parameters
        ----------
        request : starlette.requests.Request
            Its optional query parameter ``deboor``: the parameter of the de Boor
            scaffolding; the other display options take their defaults.

        Returns
        -------
        starlette.responses.JSONResponse
            200 ``{"ok": true, "note": "", "scene", "undo", "redo", "version"}``
            (:func:`gnurbs.lab.scene.scene`, computed in a worker thread); 400
            ``{"error"}`` when ``deboor`` is not a finite number.
        """
        try:
            t = request.query_params.get("deboor")
            view = {} if t is None else {"deboor": float(t)}
            reply = await run_in_threadpool(self._op, "scene", {}, view)
        except (GnurbsError, ValueError) as exc:
            return _error(exc)
        return JSONResponse(reply)

    async def post_op(self, request: Request) -> Response:
        """``POST /api/op``: one edit (or ``scene``, ``undo``, ``redo``, ``save``).

        The request counts as an edit for the warm-up's quiet wait
        (:meth:`gnurbs.lab.live.Live.touch`); the operation runs in a worker thread.

        Parameters
        ----------
        request : starlette.requests.Request
            Its body: ``{"op": NAME, "args": {...}, "view": {...}}`` (an ``id`` is allowed
            and unused; :func:`~gnurbs.lab.protocol.parse_message`). ``NAME`` is an
            operation of :data:`~gnurbs.lab.operations.OPERATIONS` (``args`` checked
            against its specs) or ``scene``, ``undo``, ``redo``, ``save`` (``args``
            ignored); ``view`` holds the display options of the reply's scene
            (:func:`~gnurbs.lab.scene.parse_view`).

        Returns
        -------
        starlette.responses.JSONResponse
            200 ``{"ok": true, "note", "scene", "undo", "redo", "version"}`` (``note``: the
            edit's note, ``"saved PATH"`` after ``save``, ``"nothing to undo"``; ``done``
            added for ``undo`` and ``redo``: whether a step was taken); 400 ``{"error"}``
            for an invalid message, view or arguments, an edit the library refuses or a
            ``save`` without FILE (the document unchanged); 413 ``{"error"}`` for a body over
            :data:`~gnurbs.lab.protocol.MAX_MESSAGE_BYTES`.
        """
        try:
            _, op, args, view = parse_message(await _body(request))
            self.live.touch()
            reply = await run_in_threadpool(self._op, op, args, view)
        except (GnurbsError, RecursionError) as exc:
            return _error(exc)
        return JSONResponse(reply)

    def _simple(self, op: str) -> Callable[[Request], Awaitable[Response]]:
        """The handler of ``POST /api/undo``, ``/api/redo`` or ``/api/save``.

        Parameters
        ----------
        op : {"undo", "redo", "save"}

        Returns
        -------
        callable
            ``async handler(request) -> JSONResponse``: reads the body (ignored; 413
            ``{"error"}`` over :data:`~gnurbs.lab.protocol.MAX_MESSAGE_BYTES`), runs ``op``
            in a worker thread and answers 200 ``{"ok": true, "note", "undo", "redo",
            "version"}`` (``done`` added for ``undo`` and ``redo``: whether a step was taken;
            ``note`` ``"nothing to undo"`` or ``"saved PATH"``), or 400 ``{"error"}`` (a
            ``save`` without FILE).
        """

        async def handler(request: Request) -> Response:
            try:
                await _body(request)
                reply = await run_in_threadpool(self._op, op, {}, {})
            except GnurbsError as exc:
                return _error(exc)
            reply.pop("scene", None)
            return JSONResponse(reply)

        return handler

    async def info(self) -> Response:
        """``GET /api/info``: what the page reads when it starts.

        Returns
        -------
        starlette.responses.JSONResponse
            200 ``{"file": FILE or null, "examples": {name: title}, "operations": [sorted
            names], "messages": [what opening the document said], "limits":
            {"max_message_bytes": 8388608}, "warmup": Live.status(), "sculpt_examples":
            {name: first docstring line}}``.
        """
        return JSONResponse(
            {
                "file": None if self.doc.file is None else str(self.doc.file),
                "examples": {k: v[0] for k, v in EXAMPLES.items()},
                "operations": sorted(OPERATIONS),
                "messages": self.doc.messages,
                "limits": {"max_message_bytes": MAX_MESSAGE_BYTES},
                "warmup": self.live.status(),
                "sculpt_examples": _sculpt_examples(),
            }
        )

    async def live_state(self) -> Response:
        """``GET /api/live``: the background compilation and the live session's state.

        Returns
        -------
        starlette.responses.JSONResponse
            200 ``{"warmup": Live.status(), "state": Live.state()}``
            (:meth:`gnurbs.lab.live.Live.status`, :meth:`gnurbs.lab.live.Live.state`).
        """
        return JSONResponse({"warmup": self.live.status(), "state": self.live.state()})

    async def pick(self, request: Request) -> Response:
        """``GET /api/pick?u=U[&v=V]``: the point, normal, ``K`` and ``H`` at ``(u, v)``.

        Parameters
        ----------
        request : starlette.requests.Request
            Its query parameters ``u`` and, for a surface document only, ``v``: finite
            numbers inside the domain.

        Returns
        -------
        starlette.responses.JSONResponse
            200 :func:`gnurbs.lab.scene.pick` (computed in a worker thread); 400
            ``{"error"}`` when ``u`` or ``v`` is missing or not a finite number, ``v`` is
            given for a curve or missing for a surface, or a parameter lies outside the
            domain.
        """
        try:
            q = request.query_params
            u = _query_number(q, "u")
            v = None if q.get("v") is None else _query_number(q, "v")
            geometry = self.doc.geometry
            if (v is None) != isinstance(geometry, Curve):
                raise ProtocolError("pick takes u (and v for a surface document)")
            _in_domain(geometry, u, v)
            return JSONResponse(await run_in_threadpool(pick, geometry, u, v))
        except GnurbsError as exc:
            return _error(exc)

    async def sculpt(self, request: Request) -> Response:
        """``POST /api/sculpt``: start a sculpting job.

        One sculpting job runs at a time: a new request stops the previous one (and starts
        once it has ended), except that a live request following a live job continues the
        live session (:mod:`gnurbs.lab.live`). A job's result becomes the document as one
        undo step (the results of one ``drag`` merge into one).

        Parameters
        ----------
        request : starlette.requests.Request
            Its body: a JSON object checked by :func:`gnurbs.lab.sculpting.parse` against
            the document (its dimension and control grid), with an optional ``view`` (the
            display options of the job's frames, :func:`~gnurbs.lab.scene.parse_view`).

        Returns
        -------
        starlette.responses.JSONResponse
            200 ``{"ok": true, "job": ID, ...}`` with the started job's
            :meth:`~gnurbs.lab.jobs.Job.state`; 400 ``{"error"}`` when the body is invalid
            (nothing starts); 413 ``{"error"}`` for a body over
            :data:`~gnurbs.lab.protocol.MAX_MESSAGE_BYTES`.
        """
        try:
            body: Any = loads(await _body(request))  # a dict once sculpting.parse accepts it
            geometry = self.doc.geometry
            grid = (geometry.n_ctrl,) if isinstance(geometry, Curve) else tuple(geometry.n_ctrl)
            req = sculpting.parse(body, dim=geometry.dim, grid=grid)
            view = parse_view(body.get("view") or {})
        except (GnurbsError, RecursionError) as exc:
            return _error(exc)
        job = self._start_sculpt(req, view)
        return JSONResponse({"ok": True, "job": job.id, **job.state()})

    def _start_sculpt(self, req: sculpting.Request, view: dict[str, Any]) -> Any:
        previous, self._sculpt_job = self._sculpt_job, None
        live = _live.handles(req)
        if previous is not None and not (live and previous.id in self._live_jobs):
            previous.stop()  # one sculpting job at a time: the new request wins
        else:
            previous = None  # a live drag: the session restarts from the current iterate
        if live:
            jid = self.jobs.new_id()
            self._live_jobs.add(jid)
            inner = self.live.job_function(req, view, jid)

            def live_fn(progress: Any, stop: Any) -> Any:
                if previous is not None:
                    previous.wait()
                return inner(progress, stop)

            job = self.jobs.start(f"sculpt:{req.op}", live_fn, job_id=jid)
            self._sculpt_job = job
            return job

        jid = self.jobs.new_id()
        frame = self.live.sink(jid, req.op)

        def fn(progress: Any, stop: Any) -> Any:
            self.live.stop()
            if previous is not None:
                previous.wait()
            if stop.is_set():
                return None
            self.live.view = dict(view)
            return sculpting.job_function(req, self.doc.geometry, frame)(progress, stop)

        def done(result: Any) -> None:
            if req.op == "fit":
                self.samples = req.options["samples"]
            if result is not None:
                note = f"sculpt {req.op}" + (" (stopped)" if result[1] else "")
                self.doc.commit(Edit(result[0], note=note, merge=req.drag))

        job = self.jobs.start(f"sculpt:{req.op}", fn, on_done=done, job_id=jid)
        self._sculpt_job = job
        return job

    def _with_job(
        self, handler: Callable[[Job[Any]], Awaitable[Response]]
    ) -> Callable[[Request], Awaitable[Response]]:
        """The endpoint of a ``/api/jobs/ID...`` route: ``handler`` called with the job ``ID``.

        Parameters
        ----------
        handler : callable
            ``async handler(job) -> Response`` (:meth:`job_state`, :meth:`job_stop`,
            :meth:`_job_hold`'s handlers).

        Returns
        -------
        callable
            ``async endpoint(request) -> Response``: 404 ``{"error"}`` when the path
            parameter ``id`` names no job (:meth:`gnurbs.lab.jobs.Jobs.get`; the body is not
            read), otherwise what ``handler`` answers for the job.
        """

        async def endpoint(request: Request) -> Response:
            try:
                job = self.jobs.get(request.path_params["id"])
            except GnurbsError as exc:
                return JSONResponse({"error": str(exc)}, status_code=404)
            return await handler(job)

        return endpoint

    async def job_state(self, job: Job[Any]) -> Response:
        """``GET /api/jobs/ID``: a background job's state.

        Parameters
        ----------
        job : gnurbs.lab.jobs.Job
            The job ``ID`` (an unknown ID gets 404 ``{"error"}``: :meth:`_with_job`).

        Returns
        -------
        starlette.responses.JSONResponse
            200 :meth:`gnurbs.lab.jobs.Job.state`.
        """
        return JSONResponse(job.state())

    async def job_stop(self, job: Job[Any]) -> Response:
        """``POST /api/jobs/ID/stop``: ask a job to stop (:meth:`gnurbs.lab.jobs.Job.stop`).

        Parameters
        ----------
        job : gnurbs.lab.jobs.Job
            The job asked to stop (:meth:`_with_job` has answered 404 for an unknown ID).

        Returns
        -------
        starlette.responses.JSONResponse
            200 the job's state right after the request (it stops after its current
            iteration: ``done`` may still be false).
        """
        job.stop()
        return JSONResponse(job.state())

    def _job_hold(self, resume: bool) -> Callable[[Job[Any]], Awaitable[Response]]:
        """The handler of ``POST /api/jobs/ID/pause`` or ``/resume`` (under :meth:`_with_job`).

        Parameters
        ----------
        resume : bool
            False: pause (:meth:`gnurbs.lab.live.Live.pause`); True: resume.

        Returns
        -------
        callable
            ``async handler(job) -> JSONResponse``: 400 ``{"error"}`` for a job that is not
            live; otherwise, unless the job is done, holds the live session's running job
            before its next evaluation (or lets it go on) and answers 200 with the job's
            state and ``"paused"`` (whether the session is paused).
        """

        async def handler(job: Job[Any]) -> Response:
            if job.id not in self._live_jobs:
                return JSONResponse(
                    {"error": f"job {job.id} ({job.kind}) is not a live job: it cannot pause"},
                    status_code=400,
                )
            if not job.state()["done"]:
                (self.live.resume if resume else self.live.pause)()
            return JSONResponse({**job.state(), "paused": self.live.state() == "paused"})

        return handler

    # ---------------------------------------------------------------- WebSocket

    async def _message(self, ws: WebSocket, data: str | bytes) -> None:
        mid = None
        try:
            if len(data) > MAX_MESSAGE_BYTES:
                raise TooLarge(
                    f"message of {len(data)} bytes exceeds the limit of {MAX_MESSAGE_BYTES} "
                    "bytes (8 MiB)"
                )
            mid, op, args, view = parse_message(data)
            self.live.touch()
            if self._small():  # a few ms: skip the thread hop (it costs more under load)
                reply = self._op(op, args, view)
            else:
                reply = await run_in_threadpool(self._op, op, args, view)
        except (GnurbsError, RecursionError) as exc:
            status = 413 if isinstance(exc, TooLarge) else 400
            reply = {"ok": False, "error": str(exc), "status": status}
        except Exception as exc:  # a bug: report it, keep the socket and the document
            log.exception("internal error on a WebSocket message")
            reply = {"ok": False, "error": f"internal error: {exc}", "status": 500}
        await ws.send_text(_dumps({"type": "reply", "id": mid, **reply}))

    async def websocket(self, ws: WebSocket) -> None:
        """``WS /ws``: the page's channel.

        Each message (text or binary) is a message as ``POST /api/op``'s body, with an
        optional integer ``id``. The reply is ``{"type": "reply", "id", "ok": true, ...}``
        with what ``POST /api/op`` answers, or ``{"type": "reply", "id", "ok": false,
        "error", "status"}``: status 400 (invalid or refused), 413 (over
        :data:`~gnurbs.lab.protocol.MAX_MESSAGE_BYTES`) or 500 (an internal error, logged;
        the socket and the document stay). ``id`` is null when the message could not be
        parsed. Curves of at most :data:`INLINE_MAX_CTRL` control points are edited on the
        event loop, larger curves and surfaces in a worker thread. The socket also receives the
        broadcasts: ``{"type": "changed", "version"}`` after every change, the sculpting
        frames ``{"type": "frame", ...}`` and ``{"type": "warmup", ...}``.

        Parameters
        ----------
        ws : starlette.websockets.WebSocket
            Accepted here, and a receiver of the broadcasts until it disconnects.
        """
        self.loop = asyncio.get_running_loop()
        await ws.accept()
        self.sockets.add(ws)
        try:
            while True:
                msg = await ws.receive()
                if msg["type"] == "websocket.disconnect":
                    break
                data = msg.get("text") if msg.get("text") is not None else msg.get("bytes")
                await self._message(ws, data or b"")
        except WebSocketDisconnect:
            pass
        finally:
            self.sockets.discard(ws)


def _without_request(
    handler: Callable[[], Awaitable[Response]],
) -> Callable[[Request], Awaitable[Response]]:
    """The endpoint of a route whose handler reads nothing of the request.

    Parameters
    ----------
    handler : callable
        ``async handler() -> Response`` (:class:`Guard` has checked the request already).

    Returns
    -------
    callable
        ``async endpoint(request) -> Response``: what ``handler()`` answers.
    """

    async def endpoint(request: Request) -> Response:
        return await handler()

    return endpoint


def _query_number(q: Any, key: str) -> float:
    import math

    try:
        x = float(q.get(key, ""))
    except ValueError:
        x = math.nan
    if not math.isfinite(x):
        raise ProtocolError(f"{key} must be a finite number: got {q.get(key)!r}")
    return x


def _in_domain(geometry: Any, u: float, v: float | None) -> None:
    dom = [geometry.domain] if v is None else list(geometry.domain)
    for name, t, (a, b) in zip("uv", (u, v), dom, strict=False):
        if not a <= t <= b:
            raise ProtocolError(f"{name} must lie in [{a}, {b}]: got {t}")


def _sculpt_examples() -> dict[str, str]:
    """``{name: first docstring line}`` of the ``gnurbs sculpt`` examples."""
    from .examples import sculpt_examples

    return sculpt_examples()


def create_app(
    doc: Document,
    *,
    token: str,
    hosts: set[str],
    static_dir: Path = STATIC_DIR,
    warmup: bool = False,
) -> Guard:
    """The guarded ASGI application serving ``doc``; ``warmup`` compiles the document's
    sculpting in the background (:meth:`gnurbs.lab.live.Live.warmup`).

    Parameters
    ----------
    doc : gnurbs.lab.document.Document
        The document served (the application subscribes to its changes).
    token : str
        The access token every request must give (query ``token=`` or header
        ``X-Gnurbs-Token``).
    hosts : set of str
        The accepted Host header values (:func:`allowed_hosts`); the accepted Origins are
        ``http://`` + each.
    static_dir : pathlib.Path, default STATIC_DIR
        The built bundle (the files directly in it are read once, now).
    warmup : bool, default False
        Compile the document's drag and curvature variation in the background now and
        after every change to a document of a new shape.

    Returns
    -------
    Guard
        The :class:`Guard` around the Starlette application of the routes of the module
        docstring (and ``GET /api/info``); its ``app.state.lab`` holds the handlers.
    """
    lab = _Lab(doc, token=token, static_dir=static_dir, warmup=warmup)
    routes = [
        Route("/", _without_request(lab.index)),
        Route("/static/{name}", lab.static_file),
        Route("/api/document", _without_request(lab.get_document), methods=["GET"]),
        Route("/api/document", lab.put_document, methods=["PUT"]),
        Route("/api/equivalent", _without_request(lab.equivalent)),
        Route("/api/export", _without_request(lab.export)),
        Route("/api/scene", lab.get_scene),
        Route("/api/info", _without_request(lab.info)),
        Route("/api/op", lab.post_op, methods=["POST"]),
        Route("/api/undo", lab._simple("undo"), methods=["POST"]),
        Route("/api/redo", lab._simple("redo"), methods=["POST"]),
        Route("/api/save", lab._simple("save"), methods=["POST"]),
        Route("/api/sculpt", lab.sculpt, methods=["POST"]),
        Route("/api/jobs/{id}", lab._with_job(lab.job_state)),
        Route("/api/jobs/{id}/stop", lab._with_job(lab.job_stop), methods=["POST"]),
        Route("/api/jobs/{id}/pause", lab._with_job(lab._job_hold(False)), methods=["POST"]),
        Route("/api/jobs/{id}/resume", lab._with_job(lab._job_hold(True)), methods=["POST"]),
        Route("/api/pick", lab.pick),
        Route("/api/live", _without_request(lab.live_state)),
        WebSocketRoute("/ws", lab.websocket),
    ]
    app = Starlette(routes=routes)
    app.state.lab = lab
    return Guard(app, token=token, hosts=hosts, max_bytes=MAX_MESSAGE_BYTES)
