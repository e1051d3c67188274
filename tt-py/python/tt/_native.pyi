"""The extension module of tt (Rust, PyO3): use the functions of ``tt``."""

from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import numpy.typing as npt

class BodyFileError(ValueError):
    """A body description that cannot be used (the engine's diagnostic)."""

def bodies() -> List[str]: ...
def describe(name: str) -> Dict[str, Any]: ...
class Description:
    """A body description read and derived once."""

    def __init__(self, text: str, name: str) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def parameters(self) -> Dict[str, Optional[float]]: ...

def simulate(
    body: Optional[str],
    description: Optional[Description],
    params: List[Tuple[str, float]],
    init: List[Tuple[str, float]],
    t_end: float,
    dt: float,
    rtol: float,
    atol: float,
    method: str,
    form: Optional[str],
    max_steps: int,
) -> Tuple[List[Tuple[str, npt.NDArray[np.float64]]], str, str, int]: ...
def eval(
    body: str,
    params: List[Tuple[str, float]],
    states: npt.NDArray[np.float64],
) -> npt.NDArray[np.float64]: ...
def time_default_run(repeats: int) -> List[float]:
    """The wall time (s) of each of `repeats` default runs made inside the
    extension, with no Python object: the baseline of the binding's overhead."""
    ...
def sweep(
    body: Optional[str],
    body_file: Optional[str],
    grids: List[str],
    lists: List[str],
    ranges: List[str],
    lhs: Optional[int],
    seed: int,
    params: List[Tuple[str, float]],
    init: List[Tuple[str, float]],
    t_end: float,
    dt: float,
    rtol: float,
    atol: float,
    method: str,
    form: Optional[str],
    max_steps: int,
    threads: Optional[int],
    shard: Optional[Tuple[int, int]] = None,
) -> Tuple[Dict[str, Any], List[str], int]:
    """The rows of the sweep, or of its part `shard` = (I, N) (the runs
    whose index is I - 1 modulo N, as `tt sweep --shard I/N`)."""
    ...
def sweep_outline(
    body: Optional[str],
    body_file: Optional[str],
    grids: List[str],
    lists: List[str],
    ranges: List[str],
    lhs: Optional[int],
    seed: int,
    params: List[Tuple[str, float]],
    init: List[Tuple[str, float]],
    t_end: float,
    dt: float,
    rtol: float,
    atol: float,
    method: str,
    form: Optional[str],
    max_steps: int,
) -> Tuple[List[str], int]:
    """The sweep checked as `sweep` checks it before its first run, nothing
    run: its swept keys and its number of runs."""
    ...
