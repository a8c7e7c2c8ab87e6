"""Back-driving: the paper's moves lifting and lowering the payload through gears that back-drive well, poorly or
not at all (:class:`cdpr.control.Transmission`, ch. 4–5).

:func:`transmission_study` runs the three moves and the same run backwards, loaded, through each of four gears,
from one start history of the drums.
"""

from __future__ import annotations

from .._validate import one_of
from ..control.drive import DriveParams
from ..control.transmission import Transmission
from ..identification.synthetic import MotorParams
from ..model.robot import Robot
from ..sizing.inputs import table1_robot
from .budget import MoveError, MoveStudy
from .moves import Move, paper_moves
from .simulation import _MOVE_ARRIVALS, simulate_move

__all__ = ["transmission_study"]


def _reversed_moves(robot: Robot | None = None) -> dict[str, Move]:
    """The paper's three moves (lifting or level) and the same three run backwards (lowering or level).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.

    Returns
    -------
    dict
        ``"horizontal"``, ``"diagonal"``, ``"vertical"`` (as :func:`cdpr.paper_moves`) and the same names with
        ``" back"`` → :class:`cdpr.motion.Move`.
    """
    moves = paper_moves(robot)
    return {**moves, **{f"{n} back": Move(f"{n} back", m.end, m.start) for n, m in moves.items()}}


def _transmission_gears() -> dict[str, Transmission]:
    """The gears of :func:`transmission_study`, by name.

    η_d is chapter 3.3.1's efficiency ``k_t / k_e`` of the datasheet motor
    (:meth:`cdpr.identification.MotorParams.from_datasheet`); the back-driving efficiencies are
    assumptions: as efficient as driving, at the self-locking limit, and self-locking.
    """
    m = MotorParams.from_datasheet()
    eta = m.torque_constant / m.back_emf_constant
    return {"lossless both ways (the default)": Transmission(),
            f"spur gear, η_d = η_b = {eta:.2f}": Transmission(eta, eta),
            f"self-locking limit, η_d = {eta:.2f}, η_b = 0": Transmission(eta, 0.0),
            f"self-locking, η_d = {eta:.2f}, η_b = -0.5": Transmission(eta, -0.5)}


def transmission_study(robot: Robot | None = None, transmissions: dict[str, Transmission] | None = None,
                       arrival: str = "lifting") -> MoveStudy:
    """The paper's three moves (lifting or level) and the same three run backwards (lowering or level, named
    ``"<move> back"``), each loaded through each gear (Table 4's PD, degree reading).

    One :class:`cdpr.motion.MoveStudy`, its cases named by the gear, with each case's ``transmission`` and
    ``arrival``.

    A lossy gear holds the start anywhere in its band, so the result depends on the drums' last motion before
    each move (``arrival``, as :func:`cdpr.simulate_move` names it); the lossless gear's does not.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    transmissions : dict, optional
        Name → :class:`cdpr.control.Transmission`; default four gears: lossless, a spur gear as efficient both
        ways as chapter 3.3.1's η_d = k_t / k_e, at the self-locking limit (η_b = 0), and self-locking
        (η_b = -0.5).
    arrival : str
        The start history of every move: "lifting" (default: both drums arrived against the load, at the
        gear's driving edge), "lowering", "continuing" or "reversing" (:func:`cdpr.simulate_move`).
    """
    robot = robot or table1_robot()
    transmissions = _transmission_gears() if transmissions is None else transmissions
    one_of("arrival", arrival, _MOVE_ARRIVALS)
    moves = _reversed_moves(robot)
    rows = [{n: MoveError.of(simulate_move(robot, m.start, m.end, arrival=arrival,
                                           drive=DriveParams(transmission=gear)))
             for n, m in moves.items()} for gear in transmissions.values()]
    return MoveStudy.of_errors(rows, cases=tuple(transmissions), arrival=(arrival,) * len(rows),
                               transmission=tuple(transmissions.values()))
