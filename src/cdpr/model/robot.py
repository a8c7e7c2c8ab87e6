"""The robot: a suspended planar CDPR's frame, effector and drums (paper §2.1, Fig. 1; Table 1's instance).

Coordinates follow the paper's Fig. 1: origin at the frame's bottom-left
corner, y up; the two top pulleys at (0, H) and (W, H); (x, y) is the
centre of the rectangular effector of width w and height h. All lengths in
metres. The equations on a robot (eqs. 1–2, 4, 7–8) are in
:mod:`cdpr.model.kinematics`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import non_negative, one_of, positive, real
from ..paper import PAPER

__all__ = ["Robot"]


@dataclass(frozen=True)
class Robot:
    """A suspended planar CDPR with two motors and four cables.

    Parameters
    ----------
    frame_width : float
        W, horizontal distance between the two top pulleys (m), > 0.
    frame_height : float
        H, height of the pulleys above the frame's floor (m), > 0.
    effector_width : float
        w, width of the effector (m), 0 < w < W.
    effector_height : float
        h, height of the effector (m), 0 < h < H.
    pulley_radius : float
        r, radius of the drum that winds each cable pair (m), > 0.
    cable_modulus : float
        E, Young's modulus of the cables' line (Pa), > 0: by default 2.5 GPa, nylon monofilament (inside
        :attr:`NYLON_66_MODULUS_RANGE`); only the cables' stretch (:func:`cdpr.model.stretch_map`) uses it.
    cable_diameter : float
        The line's diameter (m), > 0: by default 0.5 mm (assumed; the paper says only "a nylon cable", §3.2).

    Attributes
    ----------
    NYLON_66_MODULUS_RANGE : (float, float)
        Tensile modulus of nylon 6,6 (Pa), lowest and highest: Callister & Rethwisch, *Materials Science and
        Engineering: An Introduction*, Appendix B, Table B.2.
    PLACEMENTS : tuple of str
        Where a desired workspace of effector centres sits vertically in its frame (:meth:`desired_workspace`):
        ``"inside"``, lowest centres at y = h/2 (the effector's bottom edge on the floor y = 0); ``"floor-line"``,
        lowest centres at y = 0 (Table 1's Y read in the paper's Fig. 1 coordinates).

    Raises
    ------
    TypeError
        If a dimension is not a real number.
    ValueError
        If a dimension is not a finite positive number, or the effector does
        not fit inside the frame.
    """

    PLACEMENTS: ClassVar[tuple[str, ...]] = ("inside", "floor-line")
    NYLON_66_MODULUS_RANGE: ClassVar[tuple[float, float]] = (1.59e9, 3.79e9)

    frame_width: float
    frame_height: float
    effector_width: float
    effector_height: float
    pulley_radius: float
    cable_modulus: float = 2.5e9
    cable_diameter: float = 0.5e-3

    def __post_init__(self) -> None:
        for f in fields(self):
            unit = "Pa" if f.name == "cable_modulus" else "m"
            object.__setattr__(self, f.name, positive(f.name, getattr(self, f.name), unit))
        if self.effector_width >= self.frame_width:
            raise ValueError(
                f"effector_width must be in (0, frame_width) = (0, {self.frame_width}) m, "
                f"got {self.effector_width} m"
            )
        if self.effector_height >= self.frame_height:
            raise ValueError(
                f"effector_height must be in (0, frame_height) = (0, {self.frame_height}) m, "
                f"got {self.effector_height} m"
            )

    @classmethod
    def from_workspace(
        cls,
        length: float,
        height: float,
        effector_width: float,
        effector_height: float,
        dimension_factor: float,
        pulley_radius: float,
    ) -> Robot:
        """Size the frame from a desired workspace (paper §3.1).

        The frame is the desired workspace scaled by ``dimension_factor``:
        W = k·length and H = k·height. The desired workspace is the set of
        effector *centres* ``[(W - length)/2, (W + length)/2] × [h/2, h/2 + height]``
        (see :meth:`desired_workspace`):

        - centred horizontally, because the robot is mirror-symmetric about
          x = W/2 and the tension of one side falls to zero as the effector
          nears the other side's pulley;
        - as low as the frame allows: its lowest centres, y = h/2, put the
          effector's bottom edge on the frame's floor y = 0 (the effector
          stays inside the frame, as on :func:`cdpr.feasible_workspace`'s
          grid, :attr:`centre_bounds`). Tensions blow up as the effector
          rises towards the pulley line y = H - h/2 and fall as it hangs
          lower, so all the margin (k - 1)·height - h goes to the top.

        Coordinates in the desired workspace's own frame (origin at its
        bottom-left corner, as in the paper's Table 1 X/Y inputs) map to the
        robot's frame with :meth:`desired_to_frame`.

        Parameters
        ----------
        length, height : float
            Desired workspace, horizontal and vertical (m), > 0.
        effector_width, effector_height : float
            The effector (m), > 0.
        dimension_factor : float
            k > :meth:`min_dimension_factor` (> 1), how much larger the frame
            is than the desired workspace.
        pulley_radius : float
            Drum radius (m), > 0.

        Raises
        ------
        TypeError
            For an input that is not a real number.
        ValueError
            For a non-positive or non-finite input, k ≤ 1, an effector that
            does not fit in the frame, or a k too small for the desired
            workspace to lie strictly between and below the pulleys.
        """
        length = positive("length", length, "m")
        height = positive("height", height, "m")
        dimension_factor = real("dimension_factor", dimension_factor, lo=1.0, lo_open=True)
        robot = cls(dimension_factor * length, dimension_factor * height, effector_width,
                    effector_height, pulley_radius)
        k_min = cls.min_dimension_factor(length, height, robot.effector_width, robot.effector_height)
        if dimension_factor <= k_min:
            raise ValueError(
                f"dimension_factor must be > {k_min:.6g} for this effector and workspace (the effector's "
                f"corners must stay between and below the pulleys), got {dimension_factor!r}"
            )
        return robot

    @property
    def centre_bounds(self) -> tuple[float, float, float, float]:
        """Bounds ``(x_min, x_max, y_min, y_max)`` (m) of the effector centres
        that keep the whole effector inside the frame:
        ``[w/2, W - w/2] × [h/2, H - h/2]``."""
        w2, h2 = 0.5 * self.effector_width, 0.5 * self.effector_height
        return w2, self.frame_width - w2, h2, self.frame_height - h2

    def contains(self, x: ArrayLike, y: ArrayLike) -> bool | NDArray[np.bool_]:
        """Whether the effector centred at (x, y) lies strictly inside :attr:`centre_bounds`.

        Parameters
        ----------
        x, y : array_like
            Effector centre (m); broadcast against each other.

        Returns
        -------
        bool or ndarray of bool
            True where ``w/2 < x < W - w/2`` and ``h/2 < y < H - h/2``: the whole effector inside the frame, off
            its edges (NaN gives False).

        Examples
        --------
        >>> import cdpr
        >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
        >>> # x = w/2 = 0.1 is on the edge
        >>> robot.contains([0.7, 0.1, 1.35], 0.5).tolist()
        [True, False, False]
        """
        x_lo, x_hi, y_lo, y_hi = self.centre_bounds
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        inside = (x_lo < x) & (x < x_hi) & (y_lo < y) & (y < y_hi)
        return bool(inside) if inside.ndim == 0 else inside

    def desired_workspace(self, length: float, height: float,
                          placement: str = "inside") -> tuple[float, float, float, float]:
        """Bounds ``(x_min, x_max, y_min, y_max)`` (m) of a desired workspace
        of effector centres ``length × height``, centred horizontally.

        Parameters
        ----------
        length, height : float
            Desired workspace (m).
        placement : {"inside", "floor-line"}
            Its bottom: y = h/2 (``"inside"``, as in :meth:`from_workspace`:
            the effector's bottom edge on the floor) or y = 0
            (``"floor-line"``: Table 1's Y read as the paper's Fig. 1
            ordinate, whose origin is the frame's bottom-left corner; y = 0 is
            an origin, not a wall, so the lowest effectors reach h/2 below it).
            See :attr:`PLACEMENTS`.
        """
        one_of("placement", placement, self.PLACEMENTS)
        x0 = 0.5 * (self.frame_width - length)
        y0 = 0.5 * self.effector_height if placement == "inside" else 0.0
        return x0, x0 + length, y0, y0 + height

    def desired_centre(self, length: float, height: float, placement: str = "inside") -> tuple[float, float]:
        """Centre (x, y) (m) of :meth:`desired_workspace` ``(length, height, placement)``.

        Parameters
        ----------
        length, height : float
            Desired workspace (m).
        placement : {"inside", "floor-line"}
            As in :meth:`desired_workspace`.
        """
        x_lo, x_hi, y_lo, y_hi = self.desired_workspace(length, height, placement)
        return 0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi)

    def desired_to_frame(self, x: ArrayLike, y: ArrayLike, length: float, height: float,
                         placement: str = "inside") -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Robot-frame coordinates (m) of a point (x, y) given in the frame
        of a desired workspace ``length × height`` placed as in
        :meth:`desired_workspace` (origin at that workspace's bottom-left).

        Parameters
        ----------
        x, y : array_like
            Point in the desired workspace's frame (m).
        length, height : float
            Desired workspace (m).
        placement : {"inside", "floor-line"}
            See :meth:`desired_workspace`.
        """
        x_min, _, y_min, _ = self.desired_workspace(length, height, placement)
        return np.asarray(x, dtype=float) + x_min, np.asarray(y, dtype=float) + y_min

    def cable_geometry(self, x: ArrayLike,
                       y: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        """Horizontal and vertical legs of the cables at effector centre (x, y).

        Parameters
        ----------
        x, y : array_like
            Effector centre (m); broadcast.

        Returns
        -------
        a : ndarray
            Horizontal leg of the left cables, x - w/2 (m) (eq. 1, L1x).
        b : ndarray
            Horizontal leg of the right cables, W - (x + w/2) (m) (eq. 1, L3x).
        d : ndarray
            Vertical leg of all cables, H - (y + h/2) (m) (eq. 1, L1y = L3y).

        The three broadcast like ``x`` and ``y`` would but are not broadcast
        against each other: ``a`` and ``b`` have x's shape, ``d`` y's. ``b`` and
        ``d`` subtract the corner's coordinate in one step so that they are
        exactly 0 on the edges of :attr:`centre_bounds` (``W - x - w/2``
        would leave a rounding residue there).

        Examples
        --------
        At (0.7, 0.1): a = 0.7 - 0.1, b = 1.4 - 0.8 and d = 1 - 0.1 - 0.1 (m):

        >>> import cdpr
        >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
        >>> [float(v) for v in robot.cable_geometry(0.7, 0.1)]
        [0.6, 0.6, 0.8]
        """
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        a = x - 0.5 * self.effector_width
        b = self.frame_width - (x + 0.5 * self.effector_width)
        d = self.frame_height - (y + 0.5 * self.effector_height)
        return a, b, d

    @property
    def cable_area(self) -> float:
        """Cross-section π d²/4 of the cables' line (m²)."""
        return 0.25 * math.pi * self.cable_diameter**2

    @property
    def cable_stiffness(self) -> float:
        """EA of the cables' line (N): the force that would double a line's length."""
        return self.cable_modulus * self.cable_area

    @property
    def centre_area(self) -> float:
        """Area of :attr:`centre_bounds`, ``(W - w)(H - h)`` (m²): every centre that keeps the effector inside the
        frame, the largest a workspace can be."""
        x_lo, x_hi, y_lo, y_hi = self.centre_bounds
        return (x_hi - x_lo) * (y_hi - y_lo)

    @property
    def span(self) -> float:
        """W - w (m): horizontal distance between the pulleys left once the
        effector's width is taken out; appears in every closed form."""
        return self.frame_width - self.effector_width

    @staticmethod
    def payload_mass(mass: float | None = None) -> float:
        """Effector plus payload (kg): ``mass`` checked to be ≥ 0, or Table 1's payload (``sizing_input.payload``)
        if None; the default of every function that loads the cables.

        Parameters
        ----------
        mass : float, optional
            Mass (kg), ≥ 0.

        Examples
        --------
        >>> Robot.payload_mass(), Robot.payload_mass(0.5)
        (1.0, 0.5)
        """
        return non_negative("mass", PAPER.value("sizing_input.payload") if mass is None else mass, "kg")

    @staticmethod
    def min_dimension_factor(length: float, height: float, effector_width: float, effector_height: float) -> float:
        """Smallest dimension factor k (exclusive) for which :meth:`from_workspace` can place
        the desired workspace: its effector's corners strictly between and below the pulleys.

        With the workspace centred horizontally and its bottom at y = h/2, the corners stay
        inside when ``k > 1 + w/length`` (sides: x - w/2 > 0) and ``k > 1 + h/height``
        (top: y + h/2 < H at y = h/2 + height).

        Parameters
        ----------
        length, height : float
            Desired workspace (m), > 0.
        effector_width, effector_height : float
            The effector (m).

        Returns
        -------
        float
        """
        length, height = positive("length", length, "m"), positive("height", height, "m")
        effector_width = positive("effector_width", effector_width, "m")
        effector_height = positive("effector_height", effector_height, "m")
        return max(1.0 + effector_width / length, 1.0 + effector_height / height)
