"""DC-motor identification (paper §3.3.1): step data and its files, the measurement, the fits, the identified
motor of eqs. 11–12 and the synthetic motor that stands in for the hardware.

Step data (§3.3.1)
------------------
StepData               PWM step experiments with raw encoder counts (one row per sample).
load_step_data         Read a step-response CSV, verifying its checksum and contents.
make_step_data         Generate the synthetic step experiments (estimation, then validation), sampled at…

Step files (CSV) (§3.3.1)
-------------------------
StepSeries             One step experiment ready to fit: time (s), PWM (%) and speed (°/s).
read_step_file         One step experiment from a CSV file: time (s), PWM (%) and speed (°/s).
plant_from_json        The position plant of a model's ``to_json`` document.

Measurement (eq. 10)
--------------------
MEASUREMENTS           The measurement models the fitting functions accept (see the module docstring).

Fitting (eq. 11)
----------------
fit_percent            MATLAB ``compare``'s fit: 100 (1 - ‖y - ŷ‖ / ‖y - mean(y)‖), over the last axis.
FitResult              A model identified from sampled step data: eq. 11's ``gain·e^{-delay s}/(s + pole)`` (order 1…
identify_first_order   Fit gain/(s + pole) to a step experiment, as the paper's eq. 11 (or, with ``max_delay``,…

Richer model structures (§3.3.1, ours)
--------------------------------------
identify_second_order  Fit two real poles and no zero (the paper's procedure with 2 poles instead of 1).

The motor model (eqs. 11–12)
----------------------------
Motor                  Eq. 11's first-order velocity model ``gain / (s + pole)`` of a geared DC motor, and eq. 12…
paper_motor            The motor identified in the paper (eq. 11): 17.18 / (s + 1.933), from ``data/paper.json``.
load_input             A load torque at the output shaft as plant input, PWM %: ``100 τ / τ_stall``.

Synthetic experiments (ours)
----------------------------
MotorParams            A brushed DC gear-motor, referred to the output shaft, with the disturbance and the encoder…
"""

from .datafile import StepSeries, plant_from_json, read_step_file
from .fitting import FitResult, fit_percent, identify_first_order
from .measurement import MEASUREMENTS
from .motor_model import Motor, load_input, paper_motor
from .stepdata import StepData, load_step_data, make_step_data
from .structures import identify_second_order
from .synthetic import MotorParams

__all__ = [
    "StepData", "load_step_data", "make_step_data", "StepSeries", "read_step_file", "plant_from_json",
    "MEASUREMENTS", "fit_percent", "FitResult", "identify_first_order",
    "identify_second_order", "Motor", "paper_motor", "load_input", "MotorParams",
]
