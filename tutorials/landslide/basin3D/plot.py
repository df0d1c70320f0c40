#!/usr/bin/env python3
"""Figures and numbers of the 3D landslide basin tutorial.

gauges.png        surface elevation at the gauges, one panel per angle
crests.png        leading-crest amplitude against radial distance, for each
                  angle, with the relation of Evers et al. (2019)
surface3D.png     the free surface coloured by elevation, with the grains
                  (pyvista, off-screen), at three times
liquidVolume.png  sum(eps alpha V) over time
summary.txt       the numbers the README quotes (crests, celerity, slide)

The leading crest at a gauge is the largest elevation of the first
positive excursion that exceeds 2 mm (from the last time the surface was
within 0.1 mm of still water), at the time of the centroid of its top
(eta >= 0.8 a); it counts only if the excursion has ended (the surface
back below still water) before the run does.
"""

from pathlib import Path

import numpy as np

from demvof import data
from demvof import dem
from demvof import foam
from demvof import plot as demvofplot
from demvof.plot import plt

here = Path(__file__).resolve().parent
DEPTH = 0.25
G = 9.81
SLOPE = 45.0                    # degrees
# The gauges (system/controlDict), on radial lines from the still shoreline
# on the slide's axis, (0.40, 0)
ANGLES = (0, 30, 60, 90)        # degrees from the slide's axis
RADII = (0.4, 0.6, 0.8, 1.0)    # m, gauges in this order within an angle
FAR_RADII = (1.2, 1.4, 1.6, 1.8)    # m, on the axis (farGauges; -test only)
FREE = 1.0                      # m, r/h = 4: where the leading crest
                                # travels freely (the README)
RHO_S = 2500                    # kg/m3, the grains (DEM/in.settle)
PACKING = 0.6                   # the pile's solid fraction (landslideGeometry)
SHORE = 0.40                    # m, x of O, the still shoreline on the axis
THRESHOLD = 0.002               # m, the smallest crest counted
NOISE = 1e-4                    # m, still water within it (the gauges read
                                # round-off, 1e-8 m, before any wave)


def gauges(case=here):
    """(t, eta[time, angle, radius])."""
    t, eta = data.elevation(case)
    return t, eta.reshape(len(t), len(ANGLES), len(RADII))


def axis(case=here):
    """(radii, t, eta[time, radius]) on the slide's axis: the gauges at
    RADII and, where the basin has them (farGauges), those at FAR_RADII."""
    t, eta = gauges(case)
    radii, records = list(RADII), eta[:, 0, :]
    if (Path(case) / "postProcessing" / "farGauges").is_dir():
        tf, far = data.elevation(case, "farGauges")
        assert np.array_equal(tf, t) and far.shape[1] == len(FAR_RADII)
        radii += FAR_RADII
        records = np.hstack([records, far])
    return np.array(radii), t, records


def excursion(eta, threshold=THRESHOLD):
    """(start, end) indices of the first positive excursion that exceeds
    threshold, or None: from the last sample at or below NOISE before it
    to the first at or below still water after it, if the record gets
    there."""
    above = np.where(eta > threshold)[0]
    if above.size == 0:
        return None
    start = above[0]
    while start > 0 and eta[start - 1] > NOISE:
        start -= 1
    end = above[0]
    while end < eta.size and eta[end] > 0:
        end += 1
    return None if end == eta.size else (start, end)


def leading_crest(t, eta, threshold=THRESHOLD):
    """(amplitude, time, duration) of the first crest above threshold, or
    nans: the maximum of the first positive excursion that exceeds it, if
    that excursion ends before the record does; its time is the centroid
    of its top (eta >= 0.8 a), which a flat top leaves well defined."""
    span = excursion(eta, threshold)
    if span is None:
        return np.nan, np.nan, np.nan
    start, end = span
    crest = eta[start:end]
    a = crest.max()
    top = crest >= 0.8 * a
    tc = np.sum(t[start:end][top] * crest[top]) / np.sum(crest[top])
    return a, tc, t[end] - t[start]


def crests(case=here):
    """amplitude, time, duration [angle, radius] of the leading crests."""
    t, eta = gauges(case)
    out = np.full((3, len(ANGLES), len(RADII)), np.nan)
    for i in range(len(ANGLES)):
        for j in range(len(RADII)):
            out[:, i, j] = leading_crest(t, eta[:, i, j])
    return out


def axis_crests(case=here):
    """(radii, amplitude, time, duration) of the leading crests on the
    axis (axis())."""
    r, t, eta = axis(case)
    a, tc, dur = np.array([leading_crest(t, eta[:, j])
                           for j in range(r.size)]).T
    return r, a, tc, dur


def fitted(r):
    """The axis radii r the celerity is fitted over: r >= FREE where the
    basin reaches that far beyond it (farGauges), else outside the impact
    zone (r >= 0.6 m)."""
    return r >= (FREE if r.max() > FREE + 0.1 else 0.6)


def celerity(case=here):
    """(speed, sqrt(g (h + a)), linear phase speed) of the leading crest
    along the axis, fitted over the gauges where it travels freely
    (fitted()); a the mean crest there, the phase speed that of linear
    waves of period twice the crest's mean duration (the positive
    excursion) there."""
    r, a, tc, dur = axis_crests(case)
    used = fitted(r)
    c = np.polyfit(tc[used], r[used], 1)[0]
    T = 2 * np.mean(dur[used])
    return c, np.sqrt(G * (DEPTH + np.mean(a[used]))), phase_speed(T)


def face_celerity(case=here, level=0.8):
    """The leading crest's rising face along the axis: (speed fitted over
    r >= 0.6 m as the crest's celerity is, the speeds between neighbouring
    gauges, sqrt(g (h + a)) with their mean crest).  The face's time at a
    gauge is when the surface first reaches level a in the crest's
    excursion (the start of its top for level 0.8, interpolated); nan
    where there is no crest."""
    t, eta = gauges(case)
    a = crests(case)[0][0]
    tf = np.full(len(RADII), np.nan)
    for j in range(len(RADII)):
        e = eta[:, 0, j]
        span = excursion(e)
        if span is None:
            continue
        k = span[0] + int(np.argmax(e[span[0]:span[1]] >= level * a[j]))
        if k == 0:
            continue
        w = (level * a[j] - e[k - 1]) / (e[k] - e[k - 1])
        tf[j] = t[k - 1] + w * (t[k] - t[k - 1])
    r = np.array(RADII)
    ok = np.isfinite(tf) & (r >= 0.6)
    c = np.polyfit(tf[ok], r[ok], 1)[0] if ok.sum() >= 2 else np.nan
    return (c, np.diff(r) / np.diff(tf),
            np.sqrt(G * (DEPTH + 0.5 * (a[1:] + a[:-1]))))


def runout(case=here, strip=0.1):
    """The grains' front on the axis (the largest x of the centres of the
    grains within strip of it) at the times the leading crest passes the
    axis gauges (from the written times, interpolated; nan outside them),
    as a radius from O."""
    tc = crests(case)[1][0]
    t, front = [], []
    for time, grains in dem.particle_series(foam.Case(Path(case))):
        x = grains["points"][np.abs(grains["points"][:, 1]) < strip, 0]
        if x.size:
            t.append(time)
            front.append(x.max())
    return np.interp(tc, t, front, left=np.nan, right=np.nan) - SHORE


def phase_speed(T, h=DEPTH):
    """omega/k of linear waves of period T in depth h (omega^2 = g k tanh(k
    h), by Newton from the larger of the deep- and shallow-water wave
    numbers)."""
    omega = 2 * np.pi / T
    k = max(omega**2 / G, omega / np.sqrt(G * h))
    for _ in range(50):
        f = G * k * np.tanh(k * h) - omega**2
        df = G * np.tanh(k * h) + G * k * h / np.cosh(k * h)**2
        k -= f / df
    return omega / k


def slide(case=here):
    """The slide's numbers for the relation: its mass, width, thickness
    (the settled pile's, normal to the slope, not measured at impact) and
    volume as set up (both halves),
    and its impact speed, measured: the speed of the grains' mean velocity
    when their centroid passes the still water level (written times,
    interpolated), beside the estimate from the centroid's drop (from its
    first written time) on a slope of friction angle delta = 30 degrees
    (Evers et al. 2019, eq. 3.5)."""
    g = {k: float(v) for k, v in (
        line.split() for line in
        (Path(case) / "DEM" / "geometry.txt").read_text().splitlines())}
    series = dem.particle_series(foam.Case(Path(case)))
    t = np.array([s[0] for s in series])
    zc = np.array([s[1]["points"][:, 2].mean() for s in series])
    uc = np.array([np.linalg.norm(s[1]["velocity"].mean(axis=0))
                   for s in series])
    k = int(np.argmax(zc < DEPTH))
    w = (zc[k - 1] - DEPTH) / (zc[k - 1] - zc[k])
    measured = (1 - w) * uc[k - 1] + w * uc[k]
    dz = zc[0] - DEPTH
    estimate = np.sqrt(2 * G * dz * (1 - np.tan(np.radians(30.0))
                                     / np.tan(np.radians(SLOPE))))
    d = g["diameter"]
    grains = series[0][1]["id"].size
    mass = 2 * grains * RHO_S * np.pi / 6 * d**3
    return {"Vs": measured, "estimate": estimate, "dz": dz,
            "tImpact": (1 - w) * t[k - 1] + w * t[k],
            "s": g["wedgeLeg"] / np.sqrt(2), "mass": mass, "b": 2 * 0.2,
            "volume": mass / (RHO_S * PACKING), "grains": grains}


class Evers2019:
    """Spatial impulse waves of Evers et al. (2019),
    Landslide-generated impulse waves in reservoirs, VAW-Mitteilungen 254,
    ETH Zurich, section 3.2.4.3, eqs. 3.12 and 3.22-3.31 (as transcribed
    from the manual's spreadsheet; see the README): the first crest's
    amplitude at the edge of the impact zone and its decay with distance
    and angle, valid for r >= r0(gamma)."""

    # Table 3-3, the ranges the relation was fitted in
    RANGES = {"F": (0.4, 3.4), "S": (0.15, 0.6), "M": (0.25, 1.0),
              "V": (0.187, 0.75), "B": (0.83, 5.0), "P": (0.13, 2.08),
              "r/h": (1.0, 16.0)}

    def __init__(self, sl, h=DEPTH, alpha=SLOPE):
        self.h = h
        self.cosEff = np.cos(np.radians(6.0 / 7 * alpha))
        self.F = sl["Vs"] / np.sqrt(G * h)
        self.S = sl["s"] / h
        self.M = sl["mass"] / (1000 * sl["b"] * h**2)
        self.V = sl["volume"] / (sl["b"] * h**2)
        self.B = sl["b"] / h
        self.P = self.F * self.S**0.5 * self.M**0.25 * self.cosEff**0.5
        self.r00 = 2.5 * (self.P * self.B * self.cosEff)**0.25 * h
        self.r090 = sl["b"] / 2 + 1.5 * (self.P * self.cosEff)**0.25 * h
        self.a0 = 0.20 * self.P**0.5 * self.B**0.75 * self.cosEff**0.25 * h

    def r0(self, gamma):
        """Radius of the impact zone at gamma degrees (eq. 3.24)."""
        g = np.radians(gamma)
        return np.sqrt(self.r00**2 * self.r090**2
                       / (self.r00**2 * np.sin(g)**2
                          + self.r090**2 * np.cos(g)**2))

    def crest(self, r, gamma):
        """First-crest amplitude at r (nan inside the impact zone)."""
        rs = np.asarray(r, float) - self.r0(gamma)
        root = np.sqrt(np.where(rs >= 0, rs, np.nan) / self.h)
        decay = np.exp(-0.4 * (self.a0 / self.h)**-0.3 * root)
        spread = (1 / np.cosh(3.2 * gamma / 90.0))**(
            self.cosEff * np.exp(-0.15 * root))
        return self.a0 * decay * spread

    def outside(self):
        """The parameters outside the relation's ranges, as text."""
        values = {"F": self.F, "S": self.S, "M": self.M, "V": self.V,
                  "B": self.B, "P": self.P}
        return ["%s = %.2f (range %g-%g)" % (k, v, *self.RANGES[k])
                for k, v in values.items()
                if not self.RANGES[k][0] <= v <= self.RANGES[k][1]]


def plot_gauges(case, out):
    t, eta = gauges(case)
    fig, axes = plt.subplots(len(ANGLES), 1, sharex=True, figsize=(7, 8))
    ra, ta, ea = axis(case)
    for i, ax in enumerate(axes):
        for j, r in enumerate(RADII):
            ax.plot(t, 100 * eta[:, i, j], lw=1.0, label="r = %.1f m" % r)
        if i == 0:
            # The axis beyond (farGauges), where the basin has them
            for j in range(len(RADII), ra.size):
                ax.plot(ta, 100 * ea[:, j], "--", lw=0.8,
                        label="r = %.1f m" % ra[j])
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_ylabel("eta [cm]")
        title = ("%d degrees from the axis" % ANGLES[i] if ANGLES[i] < 90
                 else "90 degrees: along the still shoreline")
        ax.set_title(title, fontsize=9)
    axes[0].legend(fontsize=8, ncol=4)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def plot_crests(case, out, relation):
    a = crests(case)[0]
    ra, axisCrests = axis_crests(case)[:2]
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for i, gamma in enumerate(ANGLES):
        # (the axis out to its farthest gauge)
        r, crest = (ra, axisCrests) if i == 0 else (RADII, a[i])
        line, = ax.plot(r, 100 * crest, "o-", label="%d deg" % gamma)
        if gamma < 90:
            # (the 90 degree gauges are on the shoreline, the relation's
            # 90 degrees a radial line in the water: not compared)
            r = np.linspace(relation.r0(gamma), ra.max() + 0.1, 50)
            ax.plot(r, 100 * relation.crest(r, gamma), "--",
                    color=line.get_color(), lw=0.9)
    ax.set_xlabel("radial distance r [m]")
    ax.set_ylabel("leading crest amplitude [cm]")
    ax.set_title("Leading crest (o) and Evers et al. 2019, eq. 3.29 (--),\n"
                 "from the edge of its impact zone r0(gamma) on", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def render(case, out, times):
    """The free surface (alpha = 0.5) coloured by elevation, and the
    grains, of the whole basin (the computed half and its mirror image),
    seen from above offshore."""
    pv, reader, available = demvofplot.foam_reader(case)
    plotter = pv.Plotter(off_screen=True, shape=(1, len(times)),
                         window_size=(600 * len(times), 520))
    for k, t in enumerate(times):
        tt = available[np.argmin(np.abs(available - t))]
        reader.set_active_time_value(tt)
        mesh = reader.read()["internalMesh"].cell_data_to_point_data()
        plotter.subplot(0, k)
        surface = mesh.contour([0.5], scalars="alpha.water")
        if surface.n_points:
            # Both halves: the computed one and its mirror image
            surface = surface.merge(
                surface.reflect((0, 1, 0), point=(0, 0, 0)))
            surface["elevation [cm]"] = 100 * (surface.points[:, 2] - DEPTH)
            plotter.add_mesh(surface, scalars="elevation [cm]",
                             cmap="coolwarm", clim=(-4, 4))
        path = Path(case) / "VTK" / "particles" / ("particles_%g.vtk" % tt)
        if path.exists():
            grains = pv.read(str(path))
            if grains.n_points:
                glyphs = grains.glyph(
                    scale="radius", factor=2.0,
                    geom=pv.Sphere(theta_resolution=8, phi_resolution=8))
                plotter.add_mesh(glyphs.merge(glyphs.reflect(
                    (0, 1, 0), point=(0, 0, 0))), color="sienna")
        plotter.add_text("t = %.2f s" % tt, font_size=10)
        plotter.camera_position = [(2.9, -1.9, 1.7), (0.75, 0.0, 0.2),
                                   (0, 0, 1)]
    plotter.screenshot(str(out))
    plotter.close()


def summary(case, sl, relation):
    a, tc, _ = crests(case)
    c, shallow, linear = celerity(case)
    e = relation
    lines = [
        "slide: %d grains per half, %.1f kg and %.4f m3 (both halves), "
        "width %.1f m, thickness %.3f m" % (sl["grains"], sl["mass"],
                                          sl["volume"], sl["b"], sl["s"]),
        "impact: centroid at still water at %.3f s, speed %.2f m/s "
        "(estimate from its drop %.3f m: %.2f m/s)"
        % (sl["tImpact"], sl["Vs"], sl["dz"], sl["estimate"]),
        "Evers et al. 2019: F = %.2f, S = %.2f, M = %.2f, V = %.2f, "
        "B = %.2f, P = %.2f" % (e.F, e.S, e.M, e.V, e.B, e.P),
        "  impact zone r0(0) = %.2f m, r0(90) = %.2f m; first crest at its "
        "edge a0 = %.2f cm" % (e.r00, e.r090, 100 * e.a0),
        "  outside the ranges: %s" % (", ".join(e.outside()) or "none")]
    for i, gamma in enumerate(ANGLES):
        lines.append("%2d deg: crest [cm] %s at t [s] %s" % (
            gamma, " ".join("%.2f" % (100 * x) for x in a[i]),
            " ".join("%.3f" % x for x in tc[i])))
        if gamma < 90:
            lines.append("        Evers [cm]  %s" % " ".join(
                "%.2f" % (100 * e.crest(r, gamma)) for r in RADII))
    r, ax, tx = axis_crests(case)[:3]
    beyond = slice(len(RADII), None)
    if r.size > len(RADII):
        lines.append("axis beyond, r = %s m: crest [cm] %s at t [s] %s" % (
            " / ".join("%.1f" % x for x in r[beyond]),
            " ".join("%.2f" % (100 * x) for x in ax[beyond]),
            " ".join("%.3f" % x for x in tx[beyond])))
    used = r[fitted(r)]
    lines.append("celerity of the leading crest along the axis (r = "
                 "%.1f-%.1f m) %.3f m/s; sqrt(g (h + a)) %.3f m/s (%+.1f %%); "
                 "linear phase speed at its period %.3f m/s" % (
                     used[0], used[-1], c, shallow,
                     100 * (c / shallow - 1), linear))
    cf, pairs, local = face_celerity(case)
    lines.append("its rising face (first eta >= 0.8 a) %.3f m/s; between "
                 "neighbouring gauges %s m/s, sqrt(g (h + a)) there %s m/s"
                 % (cf, " ".join("%.3f" % x for x in pairs),
                    " ".join("%.3f" % x for x in local)))
    lines.append("grains' front on the axis when the crest passes r = %s m: "
                 "r = %s m" % (" / ".join("%.1f" % r for r in RADII),
                               " / ".join("%.2f" % r for r in runout(case))))
    (Path(case) / "summary.txt").write_text("\n".join(lines) + "\n")


def main():
    sl = slide(here)
    relation = Evers2019(sl)
    plot_gauges(here, here / "gauges.png")
    plot_crests(here, here / "crests.png", relation)
    demvofplot.plot_liquid_volume(here, here / "liquidVolume.png")
    t = data.elevation(here)[0]
    render(here, here / "surface3D.png",
           [0.3 * t[-1], 0.6 * t[-1], t[-1]])
    summary(here, sl, relation)


if __name__ == "__main__":
    main()
