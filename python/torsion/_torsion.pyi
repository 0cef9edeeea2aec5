# Type hints of the compiled module (python/module.cpp, studies.cpp).
from enum import IntEnum
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Speeds = Tuple[float, float, int]

class ModelError(ValueError):
    """A model file that cannot be used: 'file:line:col: key: message'."""

class UsageError(ValueError):
    """A keyword argument that cannot be used: 'keyword: message'."""

class Status(IntEnum):
    OK: int
    SOLVER_FAILED: int
    NON_FINITE: int
    INFEASIBLE: int

class Evaluator:
    @property
    def design_names(self) -> List[str]: ...
    @property
    def bounds(self) -> List[Tuple[float, float]]: ...
    @property
    def nominal(self) -> npt.NDArray[np.float64]: ...
    @property
    def objective_names(self) -> List[str]: ...
    @property
    def scenario(self) -> str: ...
    @property
    def speeds_rpm(self) -> npt.NDArray[np.float64]: ...
    @overload
    def evaluate(self, X: ArrayLike, threads: int = 0,
                 return_status: bool = False) -> npt.NDArray[np.float64]: ...
    @overload
    def evaluate(self, X: ArrayLike, threads: int = 0, *,
                 return_status: bool) -> Union[npt.NDArray[np.float64],
                                               Tuple[npt.NDArray[np.float64], npt.NDArray[np.int32]]]: ...
    def sweep(self, design: Optional[ArrayLike] = None,
              signals: Optional[Sequence[str]] = None) -> Dict[str, Any]: ...

class Model:
    @property
    def name(self) -> str: ...
    @property
    def file(self) -> str: ...
    @property
    def scenarios(self) -> List[str]: ...
    @property
    def parameter_names(self) -> List[str]: ...
    @property
    def design_names(self) -> List[str]: ...
    @property
    def signal_names(self) -> List[str]: ...
    @property
    def nodes(self) -> List[str]: ...
    @property
    def warnings(self) -> List[str]: ...
    def evaluator(self, *, scenario: Optional[str] = None, set: Dict[str, float] = ...,
                  protocol: Optional[str] = None, duration: Optional[float] = None,
                  speeds: Optional[Speeds] = None, solver: str = "auto",
                  tolerance: float = 1e-8) -> Evaluator: ...
    def modes(self, *, rpm: Optional[float] = None, scenario: Optional[str] = None,
              set: Dict[str, float] = ...,
              design: Optional[ArrayLike] = None,
              linearize: str = "operating-point") -> List[Dict[str, Any]]: ...
    def time_history(self, rpm: float, *, end: Optional[float] = None, step: float = 1e-3,
                     signals: Optional[Sequence[str]] = None, scenario: Optional[str] = None,
                     set: Dict[str, float] = ..., design: Optional[ArrayLike] = None,
                     tolerance: float = 1e-9) -> Dict[str, npt.NDArray[np.float64]]: ...
    def runup(self, from_rpm: float, to_rpm: float, seconds: float, *,
              orders: Optional[Sequence[float]] = None, signals: Optional[Sequence[str]] = None,
              scenario: Optional[str] = None, set: Dict[str, float] = ...,
              design: Optional[ArrayLike] = None, tolerance: float = 1e-9) -> Dict[str, Any]: ...
    # With coupling laws, the periodic orbits' coefficients and result["orbit"] per speed.
    def order_response(self, *, orders: Optional[Sequence[float]] = None,
                       signals: Optional[Sequence[str]] = None, scenario: Optional[str] = None,
                       set: Dict[str, float] = ...,
                       design: Optional[ArrayLike] = None) -> Dict[str, Any]: ...
    # The option keywords (population=, generations=, seed=, …; cov=, points=, samples=, …) are
    # the fields study.pareto and study.sensitivity declare: see help(Model.pareto).
    def pareto(self, *, scenario: Optional[str] = None, set: Dict[str, float] = ...,
               threads: int = 0, refine: Optional[bool] = None,
               **options: Union[int, float, bool, str, None]) -> Dict[str, Any]: ...
    def sensitivity(self, *, method: Optional[str] = None, scenario: Optional[str] = None,
                    set: Dict[str, float] = ..., threads: int = 0,
                    **options: Union[int, float, bool, str, None]) -> Dict[str, Any]: ...
    # Keywords starts=, max_iterations=, exact_jacobian=: the fields study.fit declares.
    def fit(self, data: Union[str, Sequence[str]] = ..., *, parameters: Optional[Sequence[str]] = None,
            scenario: Optional[str] = None, set: Dict[str, float] = ...,
            loss: Optional[str] = None, time_rpm: Optional[float] = None, threads: int = 0,
            **options: Union[int, float, bool, str, None]) -> Dict[str, Any]: ...

def load(path: str, set: Dict[str, float] = ...) -> Model: ...
