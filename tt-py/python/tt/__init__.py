"""tt: rigid bodies touching a plane, from Python.

The tippe top, the gliding heavy symmetric top, the eccentric cylinder, the
spinning egg, Euler's disk and bodies you describe yourself: their equations
of motion are derived by tt's engine, integrated and evaluated in Rust, and
come back as NumPy arrays. The numbers are those of the ``tt`` command:
``tt.simulate()`` gives the columns of ``tt simulate --output run.csv``, bit
for bit, and ``tt.eval()`` the outputs of ``tt eval``.

>>> import tt
>>> run = tt.simulate(t_end=0.5)
>>> run.names[:3]
['t', 'theta', 'theta_dot']
>>> float(run.theta[0])
0.1

Errors are exceptions with the command's messages: ``ValueError`` for bad
input (an unknown parameter, a tolerance out of range, NaN in an array),
:class:`BodyFileError` (a ``ValueError``) for a description that cannot be
used, :class:`SimulationStopped` for a run that ended before ``t_end`` and
:class:`UntrustedResult` for one whose monitors show it cannot be trusted;
both carry what was computed as ``.run``.
"""

from __future__ import annotations

import json
import math
import numbers
import os
import re
import tempfile
import uuid
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import BodyFileError

__all__ = [
    "Body",
    "BodyFileError",
    "Run",
    "SimulationStopped",
    "UntrustedResult",
    "bodies",
    "describe",
    "eval",
    "simulate",
    "sweep",
    "Sweep",
]


class SimulationStopped(RuntimeError):
    """The run ended before ``t_end``: lift-off (g_n <= 0), the model's
    equations not defined (their denominator vanishing), the body leaving the
    domain of its description, a non-finite value, or the step size or step
    count running out. ``.run`` holds every sample computed before, and
    ``.run.outcome`` says why and where."""

    def __init__(self, message: str, run: "Run") -> None:
        super().__init__(message)
        self.run = run


class UntrustedResult(RuntimeError):
    """The run reached ``t_end``, but its monitors (the energy rising, the
    Jellett integral drifting, |e3| leaving 1) show that the result cannot be
    trusted at the tolerances asked for. ``.run`` holds the run;
    ``.run.outcome["warnings"]`` says what the monitors saw."""

    def __init__(self, message: str, run: "Run") -> None:
        super().__init__(message)
        self.run = run


class Body:
    """A body described in the language of body files (docs/body-files.md),
    derived by the engine when it is made. Pass it to :func:`simulate` as
    ``body``.

    >>> egg = Body.from_description(open("examples/bodies/egg.body").read(), name="egg")  # doctest: +SKIP
    >>> run = simulate(egg, init={"theta": 1.4, "phi_dot": 80, "omega3": 13.6})  # doctest: +SKIP
    """

    def __init__(self, text: str, description: "_native.Description") -> None:
        self.text = text
        self._description = description
        #: The body's name.
        self.name: str = description.name
        #: Each parameter's default (``None`` where the description gives none).
        self.parameters: Dict[str, Optional[float]] = dict(description.parameters)

    @classmethod
    def from_description(cls, text: str, name: str = "body") -> "Body":
        """Reads and derives ``text``, a body description, once for every run
        of it; raises :class:`BodyFileError` with the engine's diagnostic
        (line, column, a caret under the offending token) if it cannot be
        used."""
        if not isinstance(text, str):
            raise TypeError(f"text must be a str, not {type(text).__name__}")
        if not isinstance(name, str):
            raise TypeError(f"name must be a str, not {type(name).__name__}")
        return cls(text, _native.Description(text, name))

    def __repr__(self) -> str:
        return f"Body.from_description(<{len(self.text)} characters>, name={self.name!r})"


class _Table:
    """Named columns of equal length, in order (``names``, ``columns``): by
    key, by attribute, and as a ``pandas.DataFrame``."""

    names: List[str]
    columns: Dict[str, np.ndarray]

    def _missing(self, name: str) -> str:
        return f"no column {name!r}"

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __getattr__(self, name: str) -> np.ndarray:
        columns = self.__dict__.get("columns", {})
        if name in columns:
            return columns[name]
        raise AttributeError(self._missing(name))

    def __len__(self) -> int:
        return len(self.columns[self.names[0]]) if self.names else 0

    def to_pandas(self) -> "Any":
        """The columns as a ``pandas.DataFrame``, in order (needs pandas)."""
        try:
            import pandas
        except ImportError as error:  # pragma: no cover - depends on the environment
            raise ImportError("to_pandas() needs pandas: pip install pandas") from error
        return pandas.DataFrame({name: self.columns[name] for name in self.names})


class Run(_Table):
    """One run: every column of ``tt simulate``'s CSV as a NumPy array
    (``run.t``, ``run.theta``, ``run["g_n"]``; ``run.names`` in order), and
    how it went. A value that does not exist at a sample (``phi_dot`` on the
    symmetry axis, the Jellett integral of a body without one) is NaN, as
    pandas reads the CSV's empty field.

    Attributes:
        names: the columns, in the CSV's order.
        columns: the arrays by name (read-only).
        body: the body's name.
        parameters, initial_state: the numbers the run was made from.
        options: the integration options.
        outcome: how the run ended (``stop``, ``completed``, ``message``,
            ``t_stop``, ``state_at_stop``, ``trusted``, ``warnings``).
        summary: the final state, the events, the monitors and the work done.
        report: the summary ``tt simulate`` prints.
    """

    def __init__(self, columns: Sequence[tuple], document: str, report: str, status: int) -> None:
        self.names: List[str] = [name for name, _ in columns]
        self.columns: Dict[str, np.ndarray] = dict(columns)
        meta = json.loads(document)
        self.body: str = meta["body"]
        self.parameters: Dict[str, float] = meta["parameters"]
        self.initial_state: Dict[str, float] = meta["initial_state"]
        self.options: Dict[str, Any] = meta["options"]
        self.outcome: Dict[str, Any] = meta["outcome"]
        self.summary: Dict[str, Any] = meta["summary"]
        self.report: str = report
        self._status = status

    @property
    def stop(self) -> str:
        """Why the run ended: ``completed``, ``lift_off``, ``invalid_model``, ..."""
        return self.outcome["stop"]

    @property
    def completed(self) -> bool:
        """Whether the run reached ``t_end``."""
        return bool(self.outcome["completed"])

    @property
    def trusted(self) -> bool:
        """Whether the monitors found nothing wrong."""
        return bool(self.outcome["trusted"])

    @property
    def events(self) -> Dict[str, Optional[float]]:
        """The times of the run's events (``None`` where it did not happen):
        ``theta_crosses_half_pi``, and ``stop`` where the run ended early."""
        return {
            "theta_crosses_half_pi": self.summary["theta_crosses_half_pi"],
            "stop": None if self.completed else self.outcome["t_stop"],
        }

    @property
    def monitors(self) -> Dict[str, Optional[float]]:
        """What the invariant monitors measured over the run."""
        keys = ("energy_increase", "energy_increase_relative", "jellett_drift", "axis_norm_deviation")
        return {key: self.summary[key] for key in keys}

    def _missing(self, name: str) -> str:
        return f"a run of the {self.__dict__.get('body', 'body')} has no column {name!r}"

    def __repr__(self) -> str:
        return f"<tt.Run {self.body}: {len(self)} samples, {self.stop}>"



class Sweep(_Table):
    """The runs of a sweep, a row each, as ``tt sweep`` writes them to its
    CSV: ``index``, the swept keys, ``class`` (inverted, tumbling,
    not_inverted, lift_off, invalid), ``t_half_pi``, ``t_stop``,
    ``theta_final``, ``omega3_final``, ``theta_spread``, ``jellett_drift``,
    ``energy_increase``, ``stop`` and ``reason``. Numbers are NumPy arrays (NaN
    where the CSV has an empty field), the words arrays of str.

    Attributes:
        names: the columns, in the CSV's order.
        columns: the arrays by name.
        keys: the swept keys.
        threads: the threads the runs were spread over (in each part, the
            most of any, for a sweep run in parts).
        shard: ``(I, N)`` for part I of N (``tt.sweep(..., shard=(I, N))``),
            ``None`` for a whole sweep.
        parts: how many parts the sweep was run in and merged from (1 for a
            sweep run in one piece, N for ``client=`` or :meth:`merge`).
    """

    def __init__(
        self,
        columns: Dict[str, Any],
        keys: List[str],
        threads: int,
        shard: Optional[Tuple[int, int]] = None,
        parts: int = 1,
    ) -> None:
        self.keys: List[str] = list(keys)
        self.names: List[str] = list(columns)
        self.columns: Dict[str, np.ndarray] = {
            name: value if isinstance(value, np.ndarray) else np.array(value, dtype=str)
            for name, value in columns.items()
        }
        for value in self.columns.values():
            value.flags.writeable = False
        self.threads: int = threads
        self.shard: Optional[Tuple[int, int]] = shard
        self.parts: int = parts

    @classmethod
    def merge(cls, parts: Sequence["Sweep"]) -> "Sweep":
        """The whole sweep from its parts, ``tt.sweep(..., shard=(I, N))``
        for I = 1 to N, given in any order, as ``tt sweep merge`` joins the
        command's: its rows in index order, bit for bit those of the sweep
        run in one piece. Refuses (``ValueError``) parts of different
        shardings, a part missing or given twice, and parts with other
        columns or keys, or whose rows are not those of their part."""
        parts = list(parts)
        if not parts:
            raise ValueError("merge: no parts given")
        for part in parts:
            if not isinstance(part, Sweep):
                raise TypeError(f"merge: the parts must be tt.Sweep, not {type(part).__name__}")
            if part.shard is None:
                raise ValueError("merge: a part is a whole sweep (no shard); give the parts of tt.sweep(..., shard=(I, N))")
        count = parts[0].shard[1]
        found: Dict[int, Sweep] = {}
        for part in parts:
            i, n = part.shard
            if n != count:
                raise ValueError(f"merge: part {i}/{n} and part {parts[0].shard[0]}/{count} are of different shardings")
            if i in found:
                raise ValueError(f"merge: part {i}/{n} is given twice")
            if part.names != parts[0].names or part.keys != parts[0].keys:
                raise ValueError(f"merge: part {i}/{n} has other columns than part {parts[0].shard[0]}/{count}: not of one sweep")
            found[i] = part
        missing = [i for i in range(1, count + 1) if i not in found]
        if missing:
            raise ValueError(f"merge: part {', '.join(f'{i}/{count}' for i in missing)} missing")
        total = sum(len(part) for part in parts)
        for i, part in found.items():
            expected = np.arange(i - 1, total, count, dtype=np.int64)
            if len(part) != len(expected) or not np.array_equal(part.columns["index"], expected):
                raise ValueError(
                    f"merge: part {i}/{count} does not hold the runs of its part of a sweep of {total} runs"
                )
        ordered = [found[i] for i in range(1, count + 1)]
        columns: Dict[str, Any] = {}
        for name in parts[0].names:
            first = parts[0].columns[name]
            if first.dtype.kind == "U":
                words: List[Any] = [None] * total
                for i, part in enumerate(ordered):
                    words[i::count] = part.columns[name].tolist()
                columns[name] = words
            else:
                merged = np.empty(total, dtype=first.dtype)
                for i, part in enumerate(ordered):
                    merged[i::count] = part.columns[name]
                columns[name] = merged
        return cls(columns, parts[0].keys, max(part.threads for part in parts), None, count)

    @property
    def counts(self) -> Dict[str, int]:
        """How many runs fell in each class."""
        classes = ("inverted", "tumbling", "not_inverted", "lift_off", "invalid")
        found = self.columns["class"]
        return {name: int(np.count_nonzero(found == name)) for name in classes}

    def _missing(self, name: str) -> str:
        return f"a sweep has no column {name!r}"

    def __repr__(self) -> str:
        counts = ", ".join(f"{name} {count}" for name, count in self.counts.items() if count)
        part = f" (part {self.shard[0]}/{self.shard[1]})" if self.shard is not None else ""
        return f"<tt.Sweep over {', '.join(self.keys)}{part}: {len(self)} runs ({counts})>"


def bodies() -> List[str]:
    """The names of the built-in bodies (``tt bodies``)."""
    return list(_native.bodies())


def describe(name: str) -> Dict[str, Any]:
    """What ``tt describe --body NAME`` shows: ``summary``, ``parameters``
    (each with its ``default`` and ``unit``), ``state`` (each with its default
    initial value), ``outputs`` (of :func:`eval`), ``conserved`` (what the
    engine proves conserved; ``None`` if it could not derive them) and
    ``description``."""
    _require_str(name, "name")
    return _native.describe(name)


def simulate(
    body: Union[str, Body] = "tippe-top",
    params: Optional[Mapping[str, float]] = None,
    init: Optional[Mapping[str, float]] = None,
    t_end: float = 12.0,
    dt: float = 0.01,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    method: str = "dop853",
    form: Optional[str] = None,
    max_steps: int = 10_000_000,
    check: bool = True,
) -> Run:
    """Integrates ``body`` from ``init`` (``tt simulate``): the defaults are
    the command's (the paper's tippe top at theta = 0.1 spinning at 155 rad/s,
    12 s, samples every 0.01 s, rtol 1e-10, atol 1e-12, DOP853, the vector
    form where the body has one). ``params`` and ``init`` name only what
    differs from the body's defaults (``tt.describe(body)``).

    The GIL is released while the run integrates, so threads run in parallel.

    With ``check`` (the default), a run that ended before ``t_end`` raises
    :class:`SimulationStopped` and one that the monitors cannot trust raises
    :class:`UntrustedResult`, as the command exits with 3 and 4; the
    exception's ``.run`` holds what was computed. With ``check=False`` the
    run is returned and ``run.completed``, ``run.trusted`` and
    ``run.outcome`` say how it went.
    """
    if isinstance(body, Body):
        name, description = None, body._description
    elif isinstance(body, str):
        name, description = body, None
    else:
        raise TypeError(f"body must be a body's name (str) or a tt.Body, not {type(body).__name__}")
    _require_str(method, "method")
    if form is not None:
        _require_str(form, "form")
    columns, document, report, status = _native.simulate(
        name,
        description,
        _named(params, "params"),
        _named(init, "init"),
        _number(t_end, "t_end"),
        _number(dt, "dt"),
        _number(rtol, "rtol"),
        _number(atol, "atol"),
        method,
        form,
        _count(max_steps, "max_steps"),
    )
    run = Run(columns, document, report, status)
    if check and status == 3:
        raise SimulationStopped(f"stopped early: {run.outcome['message']}", run)
    if check and status == 4:
        warnings = "; ".join(run.outcome["warnings"])
        raise UntrustedResult(f"the result cannot be trusted: {warnings}", run)
    return run


def eval(body: str, params: Optional[Mapping[str, float]], states: Any) -> np.ndarray:
    """The outputs of ``body`` (``tt.describe(body)["outputs"]``, in order)
    at every row of ``states``, a 2-D array with the body's state coordinates
    (``tt.describe(body)["state"]``, in order) as columns: a 2-D float array,
    a row per state, computed in Rust. ``params`` names what differs from the
    body's defaults. A state holding NaN or infinity, or one where the model is
    not defined (an output not finite), raises ``ValueError`` naming its row."""
    _require_str(body, "body")
    array = np.asarray(states)
    if array.dtype == object or not (
        np.issubdtype(array.dtype, np.floating) or np.issubdtype(array.dtype, np.integer)
    ):
        raise TypeError(f"states must be an array of numbers, not of {array.dtype}")
    if array.ndim == 1:
        raise ValueError("states must be 2-D, a row per state (for one state: states[None, :])")
    if array.ndim != 2:
        raise ValueError(f"states must be 2-D, a row per state; got {array.ndim} dimensions")
    array = np.ascontiguousarray(array, dtype=np.float64)
    return _native.eval(body, _named(params, "params"), array)


def _require_str(value: Any, what: str) -> None:
    if not isinstance(value, str):
        raise TypeError(f"{what} must be a str, not {type(value).__name__}")


def _number(value: Any, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{what} must be a number, not {type(value).__name__}")
    return float(value)


def _named(values: Optional[Mapping[str, float]], what: str) -> List[tuple]:
    if values is None:
        return []
    if not isinstance(values, Mapping):
        raise TypeError(f"{what} must be a dict of names to numbers, not {type(values).__name__}")
    named = []
    for key, value in values.items():
        if not isinstance(key, str):
            raise TypeError(f"{what}: the keys must be names (str), not {type(key).__name__}")
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise TypeError(f"{what}[{key!r}] must be a number, not {type(value).__name__}")
        if not math.isfinite(float(value)):
            raise ValueError(f"{what}: the value of {key} is not finite (got {float(value)})")
        named.append((key, float(value)))
    return named


def sweep(
    body: Union[str, Body] = "tippe-top",
    grid: Optional[Mapping[str, Sequence[float]]] = None,
    lists: Optional[Mapping[str, Sequence[float]]] = None,
    lhs: Optional[int] = None,
    ranges: Optional[Mapping[str, Sequence[float]]] = None,
    seed: int = 0,
    params: Optional[Mapping[str, float]] = None,
    init: Optional[Mapping[str, float]] = None,
    t_end: float = 12.0,
    dt: float = 0.01,
    rtol: float = 1e-10,
    atol: float = 1e-12,
    method: str = "dop853",
    form: Optional[str] = None,
    max_steps: int = 10_000_000,
    threads: Optional[int] = None,
    shard: Optional[Tuple[int, int]] = None,
    client: Any = None,
    parts: Optional[int] = None,
) -> Sweep:
    """Runs ``body`` over a grid, lists or a Latin hypercube of its
    parameters and initial values and classifies each run (``tt sweep``,
    docs/sweeps.md), on every core (or ``threads``) with the GIL released.

    ``grid={"alpha": (0.05, 0.6, 20)}`` is ``--grid alpha=0.05:0.6:20`` (start,
    end, count); ``lists={"mu": [0.1, 0.3]}`` is ``--list mu=0.1,0.3``;
    ``lhs=100, ranges={"alpha": (0.1, 0.5)}`` is ``--lhs 100 --range
    alpha=0.1:0.5`` with ``seed``. Keys are parameters, ``gamma`` (I1/I3 of a
    tippe top) or ``init.NAME`` for an initial value. The runs' options are
    those of :func:`simulate`; ``dt`` is the interval at which the classifier
    looks at a run. Rows come in index order, as in the command's CSV.

    ``shard=(I, N)`` runs part I of N only (``--shard I/N``: the runs whose
    index is I - 1 modulo N); :meth:`Sweep.merge` joins the N parts.

    ``client``, a ``dask.distributed.Client``, runs the sweep on its Dask
    cluster (needs ``pip install 'tt[dask]'``): the plan is checked here
    (a bad argument raises before any task is submitted), cut into
    ``parts`` shards (by default one per thread of the cluster's workers,
    at most one per run), each a task that runs its shard on a worker on
    ``threads`` threads (1 by default: the cluster's threads are the
    parallelism), and the parts come back merged: the same rows, bit for
    bit, as the sweep run here (given the same build of tt on the workers).
    A :class:`Body` goes to the workers as its description's text.
    """
    if not isinstance(body, (Body, str)):
        raise TypeError(f"body must be a body's name (str) or a tt.Body, not {type(body).__name__}")
    specs = {"--grid": [], "--list": [], "--range": []}
    for flag, axes, size in (("--grid", grid, 3), ("--list", lists, None), ("--range", ranges, 2)):
        for key, spec in _axes(axes, flag[2:]):
            if size is not None and len(spec) != size:
                shape = "(start, end, count)" if size == 3 else "(low, high)"
                raise ValueError(f"{flag[2:]}[{key!r}] must be {shape}, got {spec!r}")
            if flag == "--grid":
                start, end, count = spec
                text = f"{_text(start, key)}:{_text(end, key)}:{_count(count, f'grid[{key!r}]: the count')}"
            else:
                text = (":" if flag == "--range" else ",").join(_text(v, key) for v in spec)
            specs[flag].append(f"{key}={text}")
    if lhs is not None:
        lhs, seed = _count(lhs, "lhs"), _count(seed, "seed", low=0)
    else:
        seed = 0
    numbers = {name: _number(value, name) for name, value in
               (("t_end", t_end), ("dt", dt), ("rtol", rtol), ("atol", atol))}
    _require_str(method, "method")
    max_steps = _count(max_steps, "max_steps")
    if form is not None:
        _require_str(form, "form")
    if threads is not None:
        threads = _count(threads, "threads")
    if shard is not None:
        shard = _shard(shard)
    if parts is not None:
        if client is None:
            raise TypeError("parts= cuts a sweep on a Dask cluster into parts: it needs client=")
        parts = _count(parts, "parts")
    if client is not None and shard is not None:
        raise TypeError("shard= and client= do not combine: client= runs every part of the sweep")
    source: Union[str, Tuple[str, str]] = (body.name, body.text) if isinstance(body, Body) else body
    args = (
        specs["--grid"], specs["--list"], specs["--range"], lhs, seed,
        _named(params, "params"), _named(init, "init"),
        numbers["t_end"], numbers["dt"], numbers["rtol"], numbers["atol"],
        method, form, max_steps,
    )
    if client is not None:
        return _sweep_on(client, parts, source, args, threads)
    columns, keys, used = _sweep_part(source, args, threads, shard)
    return Sweep(columns, keys, used, shard)


def _native_call(source: Union[str, Tuple[str, str]], call: Any, *rest: Any) -> Any:
    """``call`` (``_native.sweep`` or ``_native.sweep_outline``) of a
    built-in body's name or a description's ``(name, text)``, written to a
    temporary file for the call."""
    if isinstance(source, str):
        return call(source, None, *rest)
    name, text = source
    # the file's name is the body's in messages; a name that is no file name
    # (white space, a slash) is spelled with _ for them
    stem = re.sub(r"[^\w.+-]", "_", name) or "body"
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, f"{stem}.body")
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(text)
        return call(None, path, *rest)


def _sweep_part(
    source: Union[str, Tuple[str, str]],
    args: tuple,
    threads: Optional[int],
    shard: Optional[Tuple[int, int]],
) -> Tuple[Dict[str, Any], List[str], int]:
    """The native sweep of ``shard`` (``None``: every run) of the sweep of
    ``args``: what a Dask task runs on its worker."""
    return _native_call(source, _native.sweep, *args, threads, shard)


def _sweep_on(
    client: Any,
    parts: Optional[int],
    source: Union[str, Tuple[str, str]],
    args: tuple,
    threads: Optional[int],
) -> Sweep:
    """The sweep of ``args`` on the Dask cluster of ``client``, in ``parts``
    shards (one per thread of its workers by default), merged."""
    try:
        import distributed
    except ImportError as error:
        raise ImportError(
            "tt.sweep(client=...) runs on a Dask cluster and needs dask.distributed: "
            "pip install distributed (or tt with its extra dask: pip install './tt-py[dask]')"
        ) from error
    if not isinstance(client, distributed.Client):
        raise TypeError(f"client must be a dask.distributed.Client, not {type(client).__name__}")
    keys, runs = _native_call(source, _native.sweep_outline, *args)
    if parts is None:
        parts = sum(client.nthreads().values())
        if parts == 0:
            raise ValueError(
                "the Dask cluster has no workers yet to count threads on: give parts= "
                "(how many tasks to cut the sweep into)"
            )
    parts = min(parts, runs)
    threads = 1 if threads is None else threads
    token = uuid.uuid4().hex[:12]
    futures = [
        client.submit(
            _sweep_part, source, args, threads, (i, parts),
            key=f"tt-sweep-{token}-part-{i}-of-{parts}", pure=False,
        )
        for i in range(1, parts + 1)
    ]
    try:
        results = client.gather(futures)
    except BaseException:
        client.cancel(futures)
        raise
    pieces = [Sweep(columns, found, used, (i, parts))
              for i, (columns, found, used) in enumerate(results, start=1)]
    whole = Sweep.merge(pieces)
    if whole.keys != keys or len(whole) != runs:
        raise RuntimeError(
            f"the parts from the Dask cluster make {len(whole)} runs over {whole.keys}, "
            f"not the {runs} runs over {keys} planned here: are the workers' tt the same?"
        )
    return whole


def _shard(value: Any) -> Tuple[int, int]:
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence) or len(value) != 2:
        raise TypeError(f"shard must be (part, count), two integers, not {value!r}")
    part, count = value
    count = _count(count, "shard: the count")
    part = _count(part, "shard: the part")
    if part > count:
        raise ValueError(f"shard: the part {part} is out of range 1 to {count}")
    return part, count


def _axes(axes: Optional[Mapping[str, Sequence[float]]], what: str) -> List[tuple]:
    if axes is None:
        return []
    if not isinstance(axes, Mapping):
        raise TypeError(f"{what} must be a dict of keys to values, not {type(axes).__name__}")
    found = []
    for key, spec in axes.items():
        if not isinstance(key, str):
            raise TypeError(f"{what}: the keys must be names (str), not {type(key).__name__}")
        if isinstance(spec, (str, bytes)) or not isinstance(spec, Sequence) and not isinstance(spec, np.ndarray):
            raise TypeError(f"{what}[{key!r}] must be a sequence of numbers, not {type(spec).__name__}")
        found.append((key, list(spec)))
    return found


def _text(value: Any, what: str) -> str:
    number = _number(value, what)
    if not math.isfinite(number):
        raise ValueError(f"{what}: the value {number} is not finite")
    return repr(number)


def _count(value: Any, what: str, low: int = 1) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < low:
        raise ValueError(f"{what} must be an integer >= {low}, got {value!r}")
    return int(value)
