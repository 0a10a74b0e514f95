"""Our systems (the triangle, the hexapod's circle) run by the Open Simulation Platform's masters through their own Python packages:
Ecos (`ecospy`, needs Debian's libtbb12) and libcosim (`libcosimpy`). Each takes an SSP file
unchanged and returns the recorded columns at the communication points after each step, with
the law selector read back from the running controller.

Both step Jacobi-style (every FMU from the outputs of the previous communication point) and
repeat the initial exchange once per component, so they are compared with
`cosim run --method jacobi`, which does the same (test_interop_masters.py)."""
import numpy as np

# The plant outputs compared; their names in the recorded columns are "plant.<name>".
OUTPUTS = ["x", "y", "phi", "q_true_1", "q_true_2", "q_true_3"]
# The same for the hexapod: the platform's position and orientation and the six leg lengths.
HEXAPOD_OUTPUTS = ["x", "y", "z", "quat_x", "quat_y", "quat_z"] + [f"q_true_{i}" for i in range(1, 7)]


def _why_not(name):
    """None if module `name` imports, else the reason (one line)."""
    try:
        __import__(name)
        return None
    except Exception as e:  # noqa: BLE001 - an OSError for a missing libtbb, an ImportError ...
        return f"{type(e).__name__}: {str(e).splitlines()[0]}"


def ecos_available():
    """None if Ecos loads, else why not."""
    return _why_not("ecospy")


def libcosim_available():
    """None if libcosim loads, else why not."""
    return _why_not("libcosimpy.CosimExecution")


def run_ecos(ssp, parameter_set, stop, step, outputs=OUTPUTS):
    """Ecos on `ssp`, initialised with the named parameter set (Ecos applies the SSP's bindings
    only for a named set). Returns (times, {column: values}, law read back)."""
    from ecospy import EcosSimulation

    n = int(round(stop / step))
    cols = {f"plant.{o}": np.empty(n) for o in outputs}
    times = np.empty(n)
    with EcosSimulation(step_size=step, ssp_path=str(ssp)) as sim:
        sim.init(parameter_set=parameter_set)
        law = sim.get_integer("controller::law")
        for k in range(n):
            times[k] = sim.step()
            for o in outputs:
                cols[f"plant.{o}"][k] = sim.get_real(f"plant::{o}")
        sim.terminate()
    return times, cols, law


def run_libcosim(ssp, stop, step, outputs=OUTPUTS):
    """libcosim on `ssp` (it applies the first parameter binding of each component, with a fixed
    step in nanoseconds). Returns (times, {column: values}, law read back)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)  # its default, DEBUG, prints every FMI call

    ns = int(round(step * 1e9))
    n = int(round(stop / step))
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=ns)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    slaves = {s.name.decode() if isinstance(s.name, bytes) else s.name: s.index for s in ex.slave_infos()}

    def vrs(slave):
        return {(v.name.decode() if isinstance(v.name, bytes) else v.name): v.reference
                for v in ex.slave_variables(slaves[slave])}

    plant, controller = vrs("plant"), vrs("controller")
    refs = [plant[o] for o in outputs]
    cols = {f"plant.{o}": np.empty(n) for o in outputs}
    times = np.empty(n)
    law = None
    for k in range(n):
        assert ex.step(), f"libcosim stopped at step {k + 1}"
        if law is None:
            law = obs.last_integer_values(slaves["controller"], [controller["law"]])[0]
        times[k] = (k + 1) * step
        for o, v in zip(outputs, obs.last_real_values(slaves["plant"], refs)):
            cols[f"plant.{o}"][k] = v
    return times, cols, law
