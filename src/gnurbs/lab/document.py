"""The lab's document: one geometry, its undo/redo history, autosave and save.

The history lives on the server, so a page reload keeps it. Every acknowledged
edit is written to the autosave file atomically (a temporary file in the same
folder, then :func:`os.replace`), so killing the server (even with SIGKILL)
loses nothing acknowledged: :meth:`Document.open` restores the autosave when it
differs from FILE and says so. FILE itself changes only on :meth:`Document.save`,
also atomically (and fsynced). The page names no paths: the document reads and
writes only FILE and its autosave ``.FILE.lab-autosave.json`` beside it.

>>> import tempfile, pathlib
>>> d = Document.open(pathlib.Path(tempfile.mkdtemp()) / "c.json")
>>> v0 = d.version
>>> _ = d.apply("insert_knot", {"u": 0.25})
>>> d.version == v0 + 1, d.undo(), d.redo(), d.can_undo
(True, True, True, True)
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .. import io as _io
from .._guards import atomic_write
from ..core.curve import Curve
from ..core.surface import Surface
from .examples import DEFAULT_EXAMPLE, example
from .operations import Edit, apply, check_geometry

__all__ = ["Document", "autosave_path", "write_atomic", "MAX_HISTORY"]

MAX_HISTORY = 500
Geometry = Curve | Surface


def autosave_path(file: Path) -> Path:
    """The autosave of ``file``: ``.NAME.lab-autosave.json`` in the same folder.

    Parameters
    ----------
    file : pathlib.Path
        The document's FILE.

    Returns
    -------
    pathlib.Path
        ``file``'s folder / ``.NAME.lab-autosave.json`` (``NAME`` is ``file.name``).
    """
    return file.with_name(f".{file.name}.lab-autosave.json")


def write_atomic(path: Path, text: str, *, sync: bool = False) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder and a rename.

    Parameters
    ----------
    path : pathlib.Path
        The file written (replaced whole, or created).
    text : str
        Its new content.
    sync : bool, default False
        Also fsync the data before the rename (:func:`gnurbs._guards.atomic_write`).
    """
    atomic_write(path, text, fsync=sync)  # the one gnurbs writer (mode kept, umask applied)


@dataclass
class Document:
    """The geometry being edited, with history; thread-safe (one lock).

    Use :meth:`open` to build one. ``version`` grows by one with every change
    (edit, undo, redo), so clients can tell stale scenes.
    """

    geometry: Geometry
    file: Path | None = None
    autosave: Path | None = None
    version: int = 0
    messages: list[str] = field(default_factory=list)
    _undo: list[tuple[Geometry, str]] = field(default_factory=list)
    _redo: list[Geometry] = field(default_factory=list)
    _merge: str = ""
    _lock: threading.RLock = field(default_factory=threading.RLock)
    _listeners: list[Callable[[int], None]] = field(default_factory=list)

    @classmethod
    def open(cls, file: Path | None, *, autosave: Path | None = None) -> Document:
        """Open ``file`` (a missing one starts from the default example and is created on
        save); restores its autosave when newer. Without ``file`` the example is edited
        and autosaved to ``autosave`` (if given).

        "Newer" means: the autosave is readable and its text differs from ``file``'s
        content as gnurbs JSON (or ``file`` is missing); :attr:`messages` says so. An
        unreadable autosave is ignored with a message. Without ``file`` an existing
        ``autosave`` is read (an unreadable one noted) but not restored.

        Parameters
        ----------
        file : pathlib.Path or None
            The gnurbs JSON file edited (resolved to an absolute path); ``None``: edit the
            default example (:data:`gnurbs.lab.examples.DEFAULT_EXAMPLE`).
        autosave : pathlib.Path or None, optional
            Where to autosave when ``file`` is None; with a ``file`` it is replaced by
            :func:`autosave_path` of it.

        Returns
        -------
        Document
            At version 0 with an empty history.

        Raises
        ------
        gnurbs.lab.protocol.ProtocolError
            When ``file`` holds a geometry over the lab's limits or a collection
            (:func:`gnurbs.lab.operations.check_geometry`); a ``file`` that is not valid
            gnurbs JSON raises the reader's error.
        """
        messages: list[str] = []
        if file is not None:
            file = Path(file).resolve()
            autosave = autosave_path(file)
        geometry: Any = None
        if file is not None and file.exists():
            geometry = check_geometry(_io.json.load(file))
        if autosave is not None and autosave.exists():
            try:
                saved = autosave.read_text(encoding="utf-8")
                restored = check_geometry(_io.loads(saved))
            except (OSError, ValueError) as exc:
                messages.append(f"ignored the unreadable autosave {autosave}: {exc}")
            else:
                current = None if geometry is None else _io.dumps(geometry)
                if file is not None and saved != current:
                    messages.append(f"restored the last unsaved edit from {autosave}")
                    geometry = restored
        if geometry is None:
            geometry = example(DEFAULT_EXAMPLE)
            if file is not None:
                messages.append(f"{file} does not exist: editing an example, saved there on save")
        return cls(geometry=geometry, file=file, autosave=autosave, messages=messages)

    # -------------------------------------------------------------- state

    @property
    def can_undo(self) -> bool:
        """Whether there is a step to undo."""
        return bool(self._undo)

    @property
    def can_redo(self) -> bool:
        """Whether there is an undone step to redo."""
        return bool(self._redo)

    def history(self) -> dict[str, int]:
        """``{"undo": n, "redo": n, "version": v}``.

        Returns
        -------
        dict of str to int
            The number of undo steps (at most :data:`MAX_HISTORY`), of redo steps, and
            :attr:`version`.
        """
        with self._lock:
            return {"undo": len(self._undo), "redo": len(self._redo), "version": self.version}

    def snapshot(self) -> tuple[Geometry, dict[str, int]]:
        """The geometry and :meth:`history` of one consistent moment.

        Returns
        -------
        geometry : gnurbs.Curve or gnurbs.Surface
        history : dict of str to int
            :meth:`history`, read under the same lock as ``geometry``.
        """
        with self._lock:
            return self.geometry, self.history()

    def dumps(self) -> str:
        """The geometry as gnurbs JSON.

        Returns
        -------
        str
            :func:`gnurbs.io.dumps` of :attr:`geometry`.
        """
        return _io.dumps(self.geometry)

    def subscribe(self, fn: Callable[[int], None]) -> None:
        """Call ``fn(version)`` after every change.

        Parameters
        ----------
        fn : callable
            ``fn(version: int) -> None``, called in the thread that made the change (an
            edit, undo or redo), with the document's lock held, after the autosave was
            written.
        """
        self._listeners.append(fn)

    # -------------------------------------------------------------- changes

    def _set(self, geometry: Geometry) -> None:
        self.geometry = geometry
        self.version += 1
        if self.autosave is not None:
            write_atomic(self.autosave, _io.dumps(geometry))
        for fn in list(self._listeners):
            fn(self.version)

    def commit(self, edit: Edit) -> None:
        """Make ``edit`` the current geometry: one undo step, or merged into the last one
        when it continues the same drag (same non-empty merge key).

        The redo steps are dropped; the oldest undo steps beyond :data:`MAX_HISTORY` too.
        The geometry is not checked here (:meth:`apply` checks).

        Parameters
        ----------
        edit : gnurbs.lab.operations.Edit
            Its ``geometry`` becomes :attr:`geometry`; its ``merge`` key decides the undo
            step.
        """
        with self._lock:
            if not (edit.merge and edit.merge == self._merge and self._undo):
                self._undo.append((self.geometry, edit.merge))
                del self._undo[:-MAX_HISTORY]
            self._merge = edit.merge
            self._redo.clear()
            self._set(edit.geometry)

    def apply(self, op: str, args: Any) -> Edit:
        """Validate and apply operation ``op``; nothing changes when it raises.

        Parameters
        ----------
        op : str
            A name of :data:`gnurbs.lab.operations.OPERATIONS`.
        args : dict
            The operation's arguments (a decoded JSON object), checked against its specs.

        Returns
        -------
        gnurbs.lab.operations.Edit
            The edit, already committed (:meth:`commit`).

        Raises
        ------
        gnurbs.lab.protocol.ProtocolError
            For an unknown operation, one that does not apply to this kind of geometry,
            invalid arguments or a result over the lab's limits; the operation's own gnurbs
            error when the library refuses the edit.
        """
        with self._lock:
            edit = apply(op, self.geometry, args)
            self.commit(edit)
            return edit

    def undo(self) -> bool:
        """Go back one step; False when there is nothing to undo.

        Returns
        -------
        bool
            Whether a step was undone (it becomes a redo step).
        """
        with self._lock:
            if not self._undo:
                return False
            self._redo.append(self.geometry)
            self._merge = ""
            self._set(self._undo.pop()[0])
            return True

    def redo(self) -> bool:
        """Redo one undone step; False when there is nothing to redo.

        Returns
        -------
        bool
            Whether a step was redone (it becomes an undo step again).
        """
        with self._lock:
            if not self._redo:
                return False
            self._undo.append((self.geometry, ""))
            self._merge = ""
            self._set(self._redo.pop())
            return True

    def save(self) -> Path:
        """Write the geometry to FILE atomically (temporary file, fsync, rename).

        Returns
        -------
        pathlib.Path
            FILE.

        Raises
        ------
        gnurbs.lab.protocol.ProtocolError
            When the document has no FILE (the lab was started without one).
        """
        from .protocol import ProtocolError

        with self._lock:
            if self.file is None:
                raise ProtocolError(
                    "no FILE to save to: start `gnurbs lab FILE`, or export the JSON from the page"
                )
            write_atomic(self.file, self.dumps(), sync=True)
            return self.file
