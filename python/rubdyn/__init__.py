"""rubdyn: blade-out and blade/casing rub simulation of flexible rotors.

The same library as the ``rubdyn`` command line, through its front door (the study layer):

    import rubdyn
    model = rubdyn.load_model("examples/reference_rotor/rotor.toml")
    diagram = rubdyn.campbell(model, rpm=numpy.linspace(0, 10000, 41))
    study = rubdyn.load_study("examples/blade_out/spin_down_6000rpm.toml")
    result = rubdyn.run(study)
    result.probe(1)          # (n, 6) numpy array: ux uy uz rx ry rz of node 1

Units: every number is in the model's consistent unit system (``model.units``: "in-lbf-s" or
"SI"; ``model.unit_names`` names each unit), times in s, speeds in rpm where a keyword says
``rpm`` and rad/s where it says ``rad_s``, angles in rad unless a key ends in ``_deg``.
Models and studies built in code use the keys of the model and study files (docs/input.md);
docs/python.md maps one to the other.
"""

from ._rubdyn import (
    METRICS,
    CampbellResult,
    CriticalSpeed,
    FrequencyResult,
    InputError,
    InteractionHistory,
    Interrupted,
    Mode,
    Model,
    ModelError,
    ModesResult,
    SolverError,
    StaticResult,
    Study,
    SweepResult,
    TransientResult,
    UnbalanceResult,
    __version__,
    load_model,
    load_deck_study,
    load_study,
    model_from_dict,
)
from ._analyses import (campbell, frequency_response, modes, run, static, sweep,
                        unbalance_response)
from ._builders import (
    ModelBuilder,
    blade_release,
    bladed_disk,
    constant_speed,
    flexible_blades,
    free_speed,
    gap_element,
    gap_ring,
    held_spool,
    load,
    nonlinear_spring,
    plowing,
    radial_gap,
    rub_strip,
    speed_table,
    spin_down,
    squeeze_film_damper,
    study,
    study_from_dict,
    transient,
    unbalance,
)
from . import _plotting

_plotting.attach()

__all__ = [
    "METRICS", "CampbellResult", "CriticalSpeed", "InputError", "InteractionHistory",
    "FrequencyResult", "Interrupted", "Mode", "Model", "ModelBuilder", "ModelError", "ModesResult", "SolverError",
    "StaticResult", "Study", "SweepResult", "TransientResult", "UnbalanceResult", "__version__",
    "blade_release", "bladed_disk", "campbell", "constant_speed", "free_speed", "frequency_response", "gap_element", "gap_ring", "held_spool", "load", "load_deck_study", "load_model", "load_study",
    "flexible_blades", "model_from_dict", "modes", "nonlinear_spring", "plowing", "radial_gap", "rub_strip", "run",
    "speed_table", "spin_down", "squeeze_film_damper", "static", "study", "study_from_dict", "sweep", "transient",
    "unbalance", "unbalance_response",
]
