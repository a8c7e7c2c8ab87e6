"""DC-motor identification (paper §3.3.1): step data and its files, the measurement, the fits, the identified
motor of eqs. 11–12 and the synthetic motor that stands in for the hardware.

Step data (§3.3.1)
------------------
STEP_DATA_FILE                  Name of the shipped step-response file in ``data/``.
StepData                        PWM step experiments with raw encoder counts (one row per sample).
load_step_data                  Read a step-response CSV, verifying its checksum and contents.
make_step_data                  Generate the synthetic step experiments (estimation, then validation), sampled at…
save_step_data                  Write ``data`` as CSV plus its ``.sha256`` file; return the SHA-256 (hex).

Step files (CSV) (§3.3.1)
-------------------------
StepTable                       The numeric columns of a CSV file.
StepSeries                      One step experiment ready to fit: time (s), PWM (%) and speed (°/s).
OUTPUT_KINDS                    What the output column holds → its unit as shown.
ACCEPTED_FORMATS                What read_step_csv takes, in words (the upload's help shows it).
decode_csv                      A file's bytes as text.
read_step_csv                   Read a table: optional ``#`` comment lines, a header line, then numeric rows…
step_series                     Pick the time, PWM and output columns of ``table`` and check they form a step…
guess_columns                   Likely (time, PWM, output, output kind) columns, by name, else the first unused…
shipped_series                  The shipped synthetic estimation experiment (cdpr.load_step_data), speed in °/s.
model_to_json                   An identified model as JSON.
plant_from_json                 The position plant (eq. 12's form.

Measurement (eq. 10)
--------------------
MEASUREMENTS                    The measurement models the fitting functions accept (see the module docstring).

Fitting (eq. 11)
----------------
fit_percent                     MATLAB ``compare``'s fit: 100 (1 - ‖y - ŷ‖ / ‖y - mean(y)‖), over the last axis.
Parameter                       One identified parameter, as FirstOrderModel.parameters and…
FirstOrderModel                 gain·e^{-delay s}/(s + pole), identified from sampled step data.
identify_first_order            Fit gain/(s + pole) to a step experiment, as the paper's eq. 11.
identify_synthetic              Regenerate the estimation experiment with ``noise`` and fit one pole to it (°/s…

Richer model structures (§3.3.1, ours)
--------------------------------------
SecondOrderModel                dc_gain·p1·p2/((s + p1)(s + p2)): two real poles, no zero.
identify_first_order_dead_time  Fit gain·e^{-delay s}/(s + pole), the dead time bounded by ``max_delay`` (s).
identify_second_order           Fit two real poles and no zero (the paper's procedure with 2 poles instead of 1).
fit_warnings                    One sentence for each parameter of ``model`` the data do not determine…

The motor model (eqs. 11–12)
----------------------------
Motor                           Eq. 11's first-order velocity model ``gain / (s + pole)`` of a geared DC motor,…
paper_motor                     The motor identified in the paper (eq. 11).
as_motor                        ``model`` as a Motor: itself if it is one, else ``Motor(model.gain, model.pole)``.
free_speed_input                PWM (%) at which the linear ``motor`` reaches the free speed.
load_input                      A load torque at the output shaft as plant input, PWM %: ``100 τ / τ_stall``.
model_inertia                   Inertia at the output shaft (kg·m²) that eq. 11 implies with Table 3's stall torque.

Synthetic experiments (ours)
----------------------------
MotorParams                     A brushed DC gear-motor, referred to the output shaft.
NoiseParams                     The disturbance and the encoder shared by every synthetic experiment.
"""

from .datafile import (
    ACCEPTED_FORMATS,
    OUTPUT_KINDS,
    StepSeries,
    StepTable,
    decode_csv,
    guess_columns,
    model_to_json,
    plant_from_json,
    read_step_csv,
    shipped_series,
    step_series,
)
from .fitting import FirstOrderModel, Parameter, fit_percent, identify_first_order, identify_synthetic
from .measurement import MEASUREMENTS
from .motor_model import Motor, as_motor, free_speed_input, load_input, model_inertia, paper_motor
from .stepdata import STEP_DATA_FILE, StepData, load_step_data, make_step_data, save_step_data
from .structures import SecondOrderModel, fit_warnings, identify_first_order_dead_time, identify_second_order
from .synthetic import MotorParams, NoiseParams

__all__ = [
    "STEP_DATA_FILE", "StepData", "load_step_data", "make_step_data", "save_step_data", "StepTable", "StepSeries",
    "OUTPUT_KINDS", "ACCEPTED_FORMATS", "decode_csv", "read_step_csv", "step_series", "guess_columns",
    "shipped_series", "model_to_json", "plant_from_json", "MEASUREMENTS", "fit_percent", "Parameter",
    "FirstOrderModel", "identify_first_order", "identify_synthetic", "SecondOrderModel",
    "identify_first_order_dead_time", "identify_second_order", "fit_warnings", "Motor", "paper_motor", "as_motor",
    "free_speed_input", "load_input", "model_inertia", "MotorParams", "NoiseParams",
]
