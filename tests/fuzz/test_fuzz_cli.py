"""Fuzz: the ``gnurbs`` command in-process through ``gnurbs.cli.main`` (seeded, issue 13).

Random command lines over ``info``, ``eval`` and ``convert`` with valid,
mutated, missing and directory inputs and hostile parameters. Each run must
exit 0, exit 1 with exactly one ``gnurbs <command>: error: ...`` line on
stderr, or exit 2 (argparse's usage error); never a traceback. ``convert``
never overwrites its input without ``--force``.
"""

from __future__ import annotations

import contextlib
import io
import random

from fuzzlib import run_case
from test_fuzz_json import _mutate, _seeds

from gnurbs.cli import main

N_RUNS = 1500

PARAMS = [
    "0.5",
    "0",
    "1",
    "0:1:3",
    "-1",
    "2",
    "nan",
    "inf",
    "1e308",
    "0:1:0",
    "0:1:-5",
    "0:1:100000000000",
    "x",
    "1j",
    "0.5:0.5:1",
    "",
    "--",
    "1e-320",
    "0:1:2:3",
]


def _cli(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(argv)
        except SystemExit as exc:  # argparse usage errors
            rc = exc.code if isinstance(exc.code, int) else 2
    return int(rc), out.getvalue(), err.getvalue()


def _check(result, label):
    rc, _out, err = result
    assert rc in (0, 1, 2), f"{label}: exit code {rc}"
    assert "Traceback" not in err, f"{label}: traceback\n{err[-2000:]}"
    if rc == 1:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("gnurbs "), f"{label}: stderr {err!r:.300}"


def test_cli_runs_exit_cleanly(tmp_path):
    rng = random.Random(7)
    seeds = _seeds()
    files = []
    for i, s in enumerate(seeds):
        p = tmp_path / f"seed{i}.json"
        p.write_bytes(s)
        files.append(p)
    for k in range(N_RUNS):
        pick = rng.randrange(5)
        if pick == 0:
            path = str(rng.choice(files))
        elif pick == 1:
            p = tmp_path / f"mut{k % 50}.json"
            p.write_bytes(_mutate(rng, rng.choice(seeds)))
            path = str(p)
        elif pick == 2:
            path = str(tmp_path / "missing.json")
        elif pick == 3:
            path = str(tmp_path)
        else:
            path = str(rng.choice(files))
        cmd = rng.choice(["info", "eval", "convert"])
        argv = [cmd, path]
        if cmd == "info" and rng.random() < 0.5:
            argv.append("--json")
        elif cmd == "eval":
            argv += ["--u=" + rng.choice(PARAMS)]
            if rng.random() < 0.5:
                argv += ["--v=" + rng.choice(PARAMS)]
            if rng.random() < 0.2:
                argv.append("--grid")
            if rng.random() < 0.2:
                argv += ["--index", rng.choice(["0", "1", "-1", "7", "x"])]
        elif cmd == "convert":
            argv.append(str(tmp_path / f"out{k % 7}.json") if rng.random() < 0.8 else path)
        before = _read(path)
        run_case("cli", " ".join(argv)[:200], lambda a=argv: _cli(a), check=_check)
        if cmd == "convert" and argv[2] == path and "--force" not in argv:
            assert _read(path) == before, f"convert overwrote its input: {argv}"


def _read(path: str) -> bytes | None:
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError:
        return None


# ------------------------------------------- the newer subcommands: demo, reproduce, sculpt, lab
# (option name, values that pass, values that must be refused before any work)
NEWER = {
    "demo": [
        ("--major-radius", ["2", "3.5"], ["nan", "inf", "-1", "0", "1e308", "x"]),
        ("--minor-radius", ["0.5", "1"], ["nan", "-0.5", "5", "1e-320", ""]),
        ("--resolution", ["2", "9"], ["0", "-3", "1", "100000000", "1.5", "x"]),
    ],
    "reproduce": [
        ("--samples", ["20"], ["2", "-1", "1000000000", "x"]),
        ("--spans", ["4"], ["0", "-2", "100000000", "1.5"]),
        ("--levels", ["2"], ["0", "-1", "100000000"]),
        ("--degrees", ["2", "3"], ["1", "0", "100000", "x"]),
        ("--radius", ["1"], ["nan", "-1", "0", "inf"]),
        ("--alpha", ["20"], ["nan", "-1", "inf", "1e300"]),
        ("--starts", ["0"], ["-1", "100000000"]),
        ("--min-weight", ["1e-6"], ["0", "1", "2", "nan"]),
        ("--phi", ["angle"], ["sideways"]),
    ],
    "sculpt": [
        ("--max-iterations", ["3"], ["0", "-5", "x", "1.5"]),
        ("--method", ["cg"], ["newton"]),
        ("", ["circle"], ["no-such-example", "--bogus"]),
    ],
    "lab": [
        ("--port", [], ["-1", "65536", "99999", "x"]),  # always refused: never starts a server
        ("--host", ["127.0.0.1"], ["256.1.1.1"]),
    ],
}
N_NEWER = 400


def test_newer_subcommands_refuse_bad_options_cleanly(tmp_path):
    """Every run has at least one refused option (so nothing expensive runs) except ``demo``
    with a small grid and ``reproduce fig4``; each exits 0, 1 (one line) or 2 (usage)."""
    rng = random.Random(13)
    (tmp_path / "file.txt").write_text("x")
    for k in range(N_NEWER):
        cmd = rng.choice(sorted(NEWER))
        options = NEWER[cmd]
        bad = rng.randrange(len(options))
        valid_run = cmd == "demo" and rng.random() < 0.05
        argv = [cmd]
        for i, (name, good, refused) in enumerate(options):
            pool = refused if (i == bad and not valid_run) or not good else good
            if i != bad and rng.random() < 0.5 and not (cmd == "lab" and name == "--port"):
                continue
            value = rng.choice(pool)
            argv += [value] if not name else [name, value]
        if cmd == "demo":
            argv += [
                "--out",
                str(tmp_path / ("file.txt" if rng.random() < 0.1 else f"d{k}")),
                "--no-png",
            ]
        elif cmd == "sculpt":
            argv += ["--out", str(tmp_path / "s"), "--no-figures", "--quiet"]
        elif cmd == "reproduce":
            argv += ["fig4"]
        run_case("cli-newer", " ".join(argv)[:200], lambda a=argv: _cli(a), check=_check)
