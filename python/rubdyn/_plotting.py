"""matplotlib pictures of every result: result.plot(...) returns the matplotlib Axes (or a
Figure for several panels). matplotlib is imported only when a picture is asked for, so the
rest of rubdyn works without it. The command line's own pictures (gnuplot) are also available
as result.save_picture(s)(...)."""

import numpy as np

from . import _rubdyn


def _pyplot():
    import matplotlib.pyplot as plt  # imported here: optional for everything but pictures
    return plt


def _axes(ax):
    return ax if ax is not None else _pyplot().subplots()[1]


def _line_style(whirl):
    return {"forward": "-", "backward": "--"}.get(whirl, ":")


def plot_campbell(self, ax=None):
    """Damped natural frequency (Hz) against speed (rpm): forward branches solid, backward
    dashed, others dotted; the n×/rev lines and the critical speeds marked."""
    ax = _axes(ax)
    rpm, f = self.rpm, self.damped_frequencies_hz
    for b, label in enumerate(self.labels):
        ax.plot(rpm, f[:, b], _line_style(self.whirl[b]), label=label)
    top = float(np.nanmax(f)) if f.size else 1.0
    for n in self.harmonics:
        ax.plot(rpm, n * rpm / 60.0, color="grey", linewidth=0.8)
        ax.annotate(f"{n:g}x", (rpm[-1], n * rpm[-1] / 60.0), fontsize=8, color="grey")
    for i, c in enumerate(self.critical_speeds):  # labels staggered: criticals come in pairs
        ax.plot(c.rpm, c.harmonic * c.rpm / 60.0, "ko", markersize=4)
        ax.annotate(f"{c.rpm:.0f} rpm {self.labels[c.branch]}", (c.rpm, c.harmonic * c.rpm / 60.0),
                    textcoords="offset points", xytext=(6, 8 + 12 * (i % 3)), fontsize=8)
    ax.set_ylim(0, top * 1.1)
    ax.set_xlabel("speed (rpm)")
    ax.set_ylabel("damped natural frequency (Hz)")
    ax.set_title(f"Campbell diagram: {self.model.name}")
    ax.grid(True)
    ax.legend(fontsize=8)
    return ax


def _lateral(model):
    """The names of the rotor's two lateral axes, a function taking an array of global columns
    (ux, uy, uz, ... or fx, fy, fz, ...) to its two components in the rotor's lateral plane, and
    the axis's name: for a rotor along z ("x", "y"), columns 0 and 1, "z"; along x ("y", "z"),
    columns 1 and 2, "x"; along a skew axis ("x'", "y'"), the projections on the rotor frame's
    x' and y', "z'"."""
    axis = model.rotor_axis
    if axis in ("x", "y", "z"):
        names = {"z": ("x", "y"), "x": ("y", "z"), "y": ("z", "x")}[axis]
        columns = ["xyz".index(a) for a in names]
        return names, lambda a: np.asarray(a)[:, columns], axis
    r = np.asarray(model.rotor_frame)
    return ("x'", "y'"), lambda a: np.asarray(a)[:, :3] @ r[:, :2], "z'"


def plot_modes(self, mode=0, ax=None):
    """Mode shape `mode` (0-based) along the rotor: real and imaginary lateral displacements
    (ux and uy for a rotor along z) against the position along it."""
    ax = _axes(ax)
    z = self.model.node_z
    order = np.argsort(z)
    shape = self.modes[mode].shape.reshape(-1, 6)  # the rotor frame: its x, y are lateral
    (gx, gy), _, axis = _lateral(self.model)
    for c, name in ((0, "u" + gx), (1, "u" + gy)):
        ax.plot(z[order], shape[order, c].real, "-o", label=f"Re {name}")
        ax.plot(z[order], shape[order, c].imag, "--", label=f"Im {name}")
    m = self.modes[mode]
    ax.set_title(f"mode {mode + 1}: {m.natural_frequency_hz:.4g} Hz, {m.kind} {m.whirl}")
    ax.set_xlabel(f"{axis} ({self.model.unit_names['length']})")
    ax.set_ylabel("shape (largest entry 1)")
    ax.grid(True)
    ax.legend(fontsize=8)
    return ax


def plot_unbalance(self, node=None, kind="bode"):
    """kind="bode": amplitude (log) and phase lag of ux and uy against rpm at node id (default:
    the first probe); kind="polar": Re against Im of ux behind the reference unbalance."""
    plt = _pyplot()
    node = self.probes[0] if node is None else node
    orbit = self.orbit(node)
    unit = self.model.unit_names["length"]
    rpm = self.rpm
    (gx, gy), lateral, _ = _lateral(self.model)
    if kind == "polar":
        fig, ax = plt.subplots()
        x = lateral(self.amplitude(node))[:, 0] * np.exp(-1j * self.reference_angle)
        ax.plot(x.real, x.imag, "-")
        ax.set_aspect("equal")
        ax.set_xlabel(f"Re u{gx} ({unit})")
        ax.set_ylabel(f"Im u{gx} ({unit})")
        ax.set_title(f"polar response at node {node} ({self.reference_label})")
        ax.grid(True)
        return fig
    if kind != "bode":
        raise ValueError(f'kind: expected "bode" or "polar", got "{kind}"')
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True)
    keep = rpm > 0
    top.semilogy(rpm[keep], orbit[f"amplitude_{gx}"][keep], "-", label="u" + gx)
    top.semilogy(rpm[keep], orbit[f"amplitude_{gy}"][keep], "--", label="u" + gy)
    top.set_ylabel(f"amplitude ({unit})")
    top.set_title(f"unbalance response at node {node}")
    top.grid(True, which="both")
    top.legend()
    for lag, style in ((f"phase_lag_{gx}_deg", "-"), (f"phase_lag_{gy}_deg", "--")):
        bottom.plot(rpm[keep], np.rad2deg(np.unwrap(np.deg2rad(orbit[lag][keep]))), style)
    bottom.set_ylabel("phase lag (deg)")
    bottom.set_xlabel("speed (rpm)")
    bottom.grid(True)
    return fig


def plot_frequency_response(self, node, dof="ux"):
    """Magnitude (log) and phase of one component at node id against frequency (Hz)."""
    plt = _pyplot()
    index = ("ux", "uy", "uz", "rx", "ry", "rz").index(dof)
    q = self.amplitude(node)[:, index]
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True)
    top.semilogy(self.frequencies_hz, np.abs(q))
    top.set_ylabel(f"|{dof}| per force")
    top.set_title(f"frequency response at node {node}, spinning at {self.spin_rpm:.0f} rpm")
    top.grid(True, which="both")
    bottom.plot(self.frequencies_hz, np.rad2deg(np.unwrap(np.angle(q))))
    bottom.set_ylabel("phase (deg)")
    bottom.set_xlabel("excitation frequency (Hz)")
    bottom.grid(True)
    return fig


def plot_static(self, component="uy", ax=None):
    """One global component (ux uy uz rx ry rz) of the static deflection against the position
    along the rotor."""
    ax = _axes(ax)
    index = ("ux", "uy", "uz", "rx", "ry", "rz").index(component)
    z = self.model.node_z
    order = np.argsort(z)
    ax.plot(z[order], self.displacement[order, index], "-o")
    unit = self.model.unit_names["length"]
    ax.set_xlabel(f"{_lateral(self.model)[2]} ({unit})")
    ax.set_ylabel(f"{component} ({unit if index < 3 else 'rad'})")
    ax.set_title(f"static deflection: {self.model.name}")
    ax.grid(True)
    return ax


def plot_transient(self, kind="displacement", nodes=None, ax=None):
    """kind: "displacement" (radial displacement from the rotor axis against time), "orbit" (the
    lateral plane: uy against ux for a rotor along z, with the clearance of each interaction),
    "speed" (rpm against time), "contact"
    (in-plane force of each interaction against time) or "supports" (radial force of each
    support against time). nodes: probe node ids (default: all probes)."""
    ax = _axes(ax)
    model = self.study.model
    length, force = model.unit_names["length"], model.unit_names["force"]
    t = self.time
    nodes = self.probes if nodes is None else nodes
    (gx, gy), lateral, _ = _lateral(model)  # the lateral plane's components of global columns
    if kind == "displacement":
        for n in nodes:
            p = lateral(self.probe(n))
            ax.plot(t, np.hypot(p[:, 0], p[:, 1]), label=f"node {n}")
        ax.set_ylabel(f"radial displacement ({length})")
    elif kind == "orbit":
        for n in nodes:
            p = lateral(self.probe(n))
            ax.plot(p[:, 0], p[:, 1], linewidth=0.6, label=f"node {n}")
        for name, h in self.interactions.items():
            c = h.clearance  # in the rotor frame's x, y: the lateral plane's
            if len(c):
                ax.plot(c[:, 0], c[:, 1], "k--", linewidth=0.8, label=f"{name} clearance")
        ax.set_aspect("equal")
        ax.set_xlabel(f"u{gx} ({length})")
        ax.set_ylabel(f"u{gy} ({length})")
    elif kind == "speed":
        ax.plot(t, self.rpm)
        ax.set_ylabel("speed (rpm)")
    elif kind == "contact":
        for name, h in self.interactions.items():
            f = lateral(h.load)
            ax.plot(t, np.hypot(f[:, 0], f[:, 1]), label=name)
        ax.set_ylabel(f"in-plane contact force ({force})")
    elif kind == "supports":
        for name, load in self.supports.items():
            f = lateral(load)
            ax.plot(t, np.hypot(f[:, 0], f[:, 1]), label=name)
        ax.set_ylabel(f"radial support force ({force})")
    else:
        raise ValueError(f'kind: expected "displacement", "orbit", "speed", "contact" or '
                         f'"supports", got "{kind}"')
    if kind != "orbit":
        ax.set_xlabel("time (s)")
    ax.set_title(f"{self.study.title} ({self.status})")
    ax.grid(True)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    return ax


def sweep_table(self):
    """The records as a numpy structured array: case, the parameters, status, the metrics,
    message (one row per recorded case)."""
    records = self.records
    names = ["case", *self.parameters, "status", *_rubdyn.METRICS, "message"]
    width = max([len(r["message"]) for r in records] + [1])
    dtype = ([("case", "i8")] + [(p, "f8") for p in self.parameters] + [("status", "U12")]
             + [(m, "f8") for m in _rubdyn.METRICS] + [("message", f"U{width}")])
    return np.array([tuple(r[n] for n in names) for r in records], dtype=dtype)


def plot_sweep(self, x, y, curves=None, ax=None, log_x=False, log_y=False):
    """Metric `y` (one of rubdyn.METRICS) against parameter `x`, one curve per value of
    parameter `curves`; cases that did not complete are drawn as crosses."""
    ax = _axes(ax)
    if y not in _rubdyn.METRICS:
        raise ValueError(f"y: expected one of {', '.join(_rubdyn.METRICS)}, got '{y}'")
    for key in (x, curves):
        if key is not None and key not in self.parameters:
            raise ValueError(f"'{key}' is not a parameter of the sweep ({', '.join(self.parameters)})")
    records = self.records
    groups = sorted({r[curves] for r in records}) if curves else [None]
    for g in groups:
        rows = sorted((r for r in records if curves is None or r[curves] == g), key=lambda r: r[x])
        done = [r for r in rows if r["status"] == "completed"]
        label = None if curves is None else f"{curves} = {g:g}"
        ax.plot([r[x] for r in done], [r[y] for r in done], "-o", markersize=3, label=label)
        failed = [r for r in rows if r["status"] != "completed" and np.isfinite(r[y])]
        if failed:
            ax.plot([r[x] for r in failed], [r[y] for r in failed], "kx")
    ax.set_xscale("log" if log_x else "linear")
    ax.set_yscale("log" if log_y else "linear")
    unit = self.summary["units"].get(y, "")
    ax.set_xlabel(x)
    ax.set_ylabel(f"{y} ({unit})" if unit else y)
    ax.grid(True)
    if curves:
        ax.legend(fontsize=8)
    return ax


def attach():
    """Gives the result classes their plot() (and the sweep its table())."""
    _rubdyn.CampbellResult.plot = plot_campbell
    _rubdyn.ModesResult.plot = plot_modes
    _rubdyn.UnbalanceResult.plot = plot_unbalance
    _rubdyn.StaticResult.plot = plot_static
    _rubdyn.FrequencyResult.plot = plot_frequency_response
    _rubdyn.TransientResult.plot = plot_transient
    _rubdyn.SweepResult.plot = plot_sweep
    _rubdyn.SweepResult.table = sweep_table
