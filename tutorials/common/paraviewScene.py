"""A demVofFoam case in ParaView: the free surface (alpha.water = 0.5), the
static solid (solidFraction = 0.5) or a frozen bed (particleFraction), and
the grains as spheres of their own diameter coloured by their speed.

For pvpython (or ParaView's Python shell); the tutorials' paraview.py call
scene().  Without a display run it under xvfb-run:

    xvfb-run -a pvpython paraview.py [time] [picture.png]
"""

import json
import os

from paraview import simple as pv


def _latest(times, wanted):
    if wanted is None:
        return times[-1] if times else 0.0
    return min(times, key=lambda t: abs(t - wanted)) if times else wanted


def grains(case_dir):
    """The particle series reader (None without one)."""
    series = os.path.join(case_dir, "VTK", "particles",
                          "particles.vtk.series")
    if not os.path.exists(series):
        return None
    return pv.OpenDataFile(series)


def fluid(case_dir, arrays=("alpha.water", "U", "p_rgh", "solidFraction",
                            "particleFraction", "voidFraction")):
    """The OpenFOAM reader of case.foam (written if missing): internal mesh,
    cell data interpolated to points."""
    foam = os.path.join(case_dir, "case.foam")
    if not os.path.exists(foam):
        open(foam, "w").close()
    reader = pv.OpenFOAMReader(FileName=foam)
    reader.MeshRegions = ["internalMesh"]
    available = list(reader.CellArrays.Available)
    reader.CellArrays = [a for a in arrays if a in available]
    reader.UpdatePipelineInformation()
    return reader


HALF_ANGLE = 15.0      # degrees: half the view's (vertical) angle


def _unit(v):
    n = sum(c * c for c in v)**0.5
    return [c / n for c in v]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0]]


def camera_distance(box, direction, view_up=(0, 0, 1), size=(1400, 600),
                    margin=1.05):
    """The distance from the box's centre along -direction at which the box
    (xmin, xmax, ymin, ymax, zmin, zmax) just fits the picture of `size`
    pixels, seen in perspective with the view angle 2 HALF_ANGLE: each
    corner within the view's height and width at its own depth."""
    import math
    d = _unit(direction)
    right = _unit(_cross(d, view_up))
    up = _cross(right, d)
    centre = [0.5 * (box[2 * k] + box[2 * k + 1]) for k in range(3)]
    dot = (lambda a, b: sum(x * y for x, y in zip(a, b)))
    tv = math.tan(math.radians(HALF_ANGLE)) / margin
    th = tv * size[0] / size[1]
    dist = 0.0
    for i in range(8):
        c = [box[2 * k + ((i >> k) & 1)] - centre[k] for k in range(3)]
        dist = max(dist, max(abs(dot(c, up)) / tv, abs(dot(c, right)) / th)
                   - dot(c, d))
    return dist


def main(argv, case_dir=".", **kwargs):
    """A tutorial's paraview.py: `[time] [picture.png]` from argv (options,
    the words starting with "-", left out), the rest as scene()'s."""
    args = [a for a in argv[1:] if not a.startswith("-")]
    return scene(case_dir, time=float(args[0]) if args else None,
                 out=args[1] if len(args) > 1 else "paraview.png", **kwargs)


def scene(case_dir=".", time=None, out="paraview.png", size=(1400, 600),
          view_up=(0, 0, 1), direction=(0, 1, 0), focus=None, solid=True,
          fill=False, top=None):
    """Render the case at time (default: the last written) to out, looking
    along direction at the box focus (xmin, xmax, ymin, ymax, zmin, zmax;
    default: the mesh's bounds, up to z = top if given: the air above
    left out); fill: the mesh coloured by the liquid fraction as well (a
    case one cell thick); returns what was shown (for tests and logs)."""
    view = pv.CreateRenderView()
    view.ViewSize = list(size)
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0

    reader = fluid(case_dir)
    times = list(reader.TimestepValues or [])
    t = _latest(times, time)
    view.ViewTime = t
    shown = {"time": t, "fluid": list(reader.CellArrays)}

    if fill:
        fd = pv.Show(reader, view)
        pv.ColorBy(fd, ("POINTS", "alpha.water"))
        alut = pv.GetColorTransferFunction("alpha.water")
        alut.RGBPoints = [0.0, 1.0, 1.0, 1.0, 1.0, 0.25, 0.5, 0.85]
        shown["fill"] = True

    surface = pv.Contour(Input=reader, ContourBy=["POINTS", "alpha.water"],
                         Isosurfaces=[0.5])
    sd = pv.Show(surface, view)
    pv.ColorBy(sd, None)
    sd.DiffuseColor = [0.3, 0.55, 0.9]
    sd.Opacity = 0.6

    if solid:
        for name, colour in (("solidFraction", [0.55, 0.45, 0.35]),
                             ("particleFraction", [0.6, 0.5, 0.3])):
            if name in reader.CellArrays:
                iso = pv.Contour(Input=reader, ContourBy=["POINTS", name],
                                 Isosurfaces=[0.25])
                d = pv.Show(iso, view)
                pv.ColorBy(d, None)
                d.DiffuseColor = colour
                shown[name] = True

    g = grains(case_dir)
    if g is not None:
        glyph = pv.Glyph(Input=g, GlyphType="Sphere")
        glyph.ScaleArray = ["POINTS", "diameter"]
        glyph.ScaleFactor = 1.0
        glyph.GlyphMode = "All Points"
        glyph.GlyphType.ThetaResolution = 12
        glyph.GlyphType.PhiResolution = 12
        gd = pv.Show(glyph, view)
        pv.ColorBy(gd, ("POINTS", "velocity", "Magnitude"))
        lut = pv.GetColorTransferFunction("velocity")
        lut.ApplyPreset("Viridis (matplotlib)", True)
        gd.SetScalarBarVisibility(view, True)
        bar = pv.GetScalarBar(lut, view)
        bar.Title = "grain speed [m/s]"
        bar.ComponentTitle = ""
        bar.TitleColor = [0, 0, 0]
        bar.LabelColor = [0, 0, 0]
        shown["grains"] = True

    # (the first render resets the camera: render first)
    pv.Render(view)

    # The camera: towards the focus box's centre along direction, far
    # enough for the box to fill the picture's height or its width
    if not focus:
        focus = list(reader.GetDataInformation().GetBounds())
        if top is not None:
            focus[5] = min(focus[5], top)
    centre = [0.5 * (focus[2 * k] + focus[2 * k + 1]) for k in range(3)]
    dist = camera_distance(focus, direction, view_up, size)
    view.CameraFocalPoint = centre
    view.CameraPosition = [c - dist * d
                           for c, d in zip(centre, _unit(direction))]
    view.CameraViewUp = list(view_up)
    view.CameraViewAngle = 2 * HALF_ANGLE
    shown["focus"] = [round(b, 6) for b in focus]
    pv.Render(view)
    pv.SaveScreenshot(out, view, ImageResolution=list(size))
    shown["picture"] = out
    print("paraview: " + json.dumps(shown))
    return shown
