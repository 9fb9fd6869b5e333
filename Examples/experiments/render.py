"""Offscreen VTK renderings of tracked meshes: panels side by side in one PNG.

VTK's OpenGL rendering needs an X server here: ensure_display() re-executes the calling script
under `xvfb-run -a` when DISPLAY is unset.
"""
import os
import shutil
import sys

import numpy as np

# The OpenGL factory overrides must be registered before any rendering object (vtkTexture,
# vtkRenderWindow, ...) is made, or the abstract base classes are instantiated.
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401,E402
import vtkmodules.vtkRenderingFreeType  # noqa: F401,E402  (text)

XVFB_SCREEN = "-screen 0 1920x1200x24 -noreset"  # -noreset: no reset race between render processes


def ensure_display():
    """Re-exec this process under xvfb-run when there is no X display (once). Returns False when
    there is no display and xvfb-run is missing (renderings are then skipped)."""
    if os.environ.get('DISPLAY'):
        return True
    if os.environ.get('SURFTRACK_UNDER_XVFB'):
        return False
    xvfb = shutil.which('xvfb-run')
    if not xvfb:
        print('warning: no DISPLAY and no xvfb-run: renderings are skipped', file=sys.stderr)
        return False
    os.environ['SURFTRACK_UNDER_XVFB'] = '1'
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(xvfb, [xvfb, '-a', '-s', XVFB_SCREEN, sys.executable] + sys.argv)


def polydata(points, tris, arrays=None, tcoords=None, scalars=None):
    """A vtkPolyData of triangles; `arrays` {name: values} as point arrays."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    poly = vtkPolyData()
    p = vtkPoints()
    p.SetDataTypeToDouble()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=1))
    poly.SetPoints(p)
    cells = vtkCellArray()
    offsets = np.arange(0, 3 * len(tris) + 1, 3, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=1),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(tris.ravel(), dtype=np.int64),
                                          deep=1))
    poly.SetPolys(cells)
    for name, values in (arrays or {}).items():
        a = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=1)
        a.SetName(name)
        poly.GetPointData().AddArray(a)
    if tcoords:
        poly.GetPointData().SetActiveTCoords(tcoords)
    if scalars:
        poly.GetPointData().SetActiveScalars(scalars)
    return poly


def error_lut(vmax):
    """Cool-to-warm: 0 (blue) .. vmax % sigma (red)."""
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction
    from vtkmodules.vtkCommonCore import vtkLookupTable
    ctf = vtkColorTransferFunction()
    ctf.SetColorSpaceToDiverging()
    ctf.AddRGBPoint(0.0, 0.23, 0.30, 0.75)
    ctf.AddRGBPoint(0.5, 0.87, 0.87, 0.87)
    ctf.AddRGBPoint(1.0, 0.71, 0.02, 0.15)
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    for i in range(256):
        r, g, b = ctf.GetColor(i / 255.0)
        lut.SetTableValue(i, r, g, b, 1.0)
    lut.SetTableRange(0.0, vmax)
    lut.Build()
    return lut


def stripe_lut():
    from vtkmodules.vtkCommonCore import vtkLookupTable
    lut = vtkLookupTable()
    lut.SetNumberOfTableValues(2)
    lut.SetTableValue(0, 0.98, 0.86, 0.45, 1.0)
    lut.SetTableValue(1, 0.55, 0.10, 0.18, 1.0)
    lut.SetTableRange(0.0, 1.0)
    lut.Build()
    return lut


def checker_texture(cells=8, pixels=32):
    """A vtkTexture of a cells x cells checker (white / blue), repeating."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkRenderingCore import vtkTexture
    from vtkmodules.util.numpy_support import numpy_to_vtk
    n = cells * pixels
    i, j = np.meshgrid(np.arange(n) // pixels, np.arange(n) // pixels, indexing='ij')
    on = ((i + j) % 2).astype(bool).ravel()
    rgb = np.empty((n * n, 3), dtype=np.uint8)
    rgb[on] = (30, 60, 150)
    rgb[~on] = (245, 245, 235)
    img = vtkImageData()
    img.SetDimensions(n, n, 1)
    a = numpy_to_vtk(rgb, deep=1)
    a.SetName('RGB')
    img.GetPointData().SetScalars(a)
    tex = vtkTexture()
    tex.SetInputData(img)
    tex.RepeatOn()
    tex.InterpolateOff()
    return tex


def bounds_of(*point_arrays):
    """(xmin, xmax, ymin, ymax, zmin, zmax) of the given (n, 3) arrays together."""
    p = np.concatenate([np.asarray(a) for a in point_arrays])
    lo, hi = p.min(axis=0), p.max(axis=0)
    return [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]]


def camera_for(bounds, azimuth=-35.0, elevation=35.0, zoom=1.0, view='oblique'):
    """Camera settings looking at the centre of `bounds` (xmin..zmax) from a direction given by
    azimuth (about z, from -y) and elevation; 'top' looks down -z."""
    b = np.asarray(bounds, dtype=float)
    c = np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2])
    radius = 0.5 * np.linalg.norm(b[1::2] - b[0::2])
    if view == 'top':
        d = np.array([0.0, 0.0, 1.0])
        up = (0.0, 1.0, 0.0)
    else:
        az, el = np.radians(azimuth), np.radians(elevation)
        d = np.array([np.sin(az) * np.cos(el), -np.cos(az) * np.cos(el), np.sin(el)])
        up = (0.0, 0.0, 1.0)
    dist = radius / np.tan(np.radians(15.0)) / zoom
    return dict(position=tuple(c + dist * d), focal=tuple(c), up=up, angle=30.0)


def render_panels(panels, path, panel_size=(320, 280), cols=None, camera=None,
                  scalar_bar=None, background=(0.32, 0.34, 0.43), title_size=15):
    """Render `panels` (dicts: poly, title, and optionally scalars + lut, texture, edges,
    color) into one PNG of cols x rows viewports with the same camera. `scalar_bar` (lut,
    title) adds a narrow viewport on the right."""
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
    from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                             vtkRenderWindow, vtkTextActor,
                                             vtkWindowToImageFilter)
    cols = cols or len(panels)
    rows = (len(panels) + cols - 1) // cols
    bar_w = 90 if scalar_bar else 0
    width, height = cols * panel_size[0] + bar_w, rows * panel_size[1]
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(0)
    win.SetSize(width, height)
    keep = []
    for i, panel in enumerate(panels):
        r, c = divmod(i, cols)
        ren = vtkRenderer()
        ren.SetBackground(*background)
        x0 = c * panel_size[0] / width
        x1 = (c + 1) * panel_size[0] / width
        y1 = 1.0 - r / rows
        y0 = 1.0 - (r + 1) / rows
        ren.SetViewport(x0, y0, x1, y1)
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(panel['poly'])
        actor = vtkActor()
        actor.SetMapper(mapper)
        prop = actor.GetProperty()
        if panel.get('scalars'):
            mapper.SetScalarModeToUsePointFieldData()
            mapper.SelectColorArray(panel['scalars'])
            mapper.SetLookupTable(panel['lut'])
            mapper.SetUseLookupTableScalarRange(1)
            mapper.ScalarVisibilityOn()
            mapper.InterpolateScalarsBeforeMappingOn()
        else:
            mapper.ScalarVisibilityOff()
            prop.SetColor(*panel.get('color', (0.85, 0.85, 0.85)))
        if panel.get('texture') is not None:
            actor.SetTexture(panel['texture'])
        if panel.get('edges'):
            prop.EdgeVisibilityOn()
            prop.SetEdgeColor(0.1, 0.1, 0.1)
            prop.SetLineWidth(1.0)
        prop.SetAmbient(0.25)
        prop.SetDiffuse(0.75)
        ren.AddActor(actor)
        text = vtkTextActor()
        text.SetInput(panel.get('title', ''))
        tp = text.GetTextProperty()
        tp.SetFontSize(title_size)
        tp.SetColor(1.0, 1.0, 1.0)
        tp.SetFontFamilyToArial()
        text.SetPosition(6, panel_size[1] - title_size - 10)
        ren.AddViewProp(text)
        cam = ren.GetActiveCamera()
        cam.SetPosition(*camera['position'])
        cam.SetFocalPoint(*camera['focal'])
        cam.SetViewUp(*camera['up'])
        cam.SetViewAngle(camera['angle'])
        ren.ResetCameraClippingRange()
        win.AddRenderer(ren)
        keep += [ren, mapper, actor, text]
    if scalar_bar:
        ren = vtkRenderer()
        ren.SetBackground(*background)
        ren.SetViewport(1.0 - bar_w / width, 0.0, 1.0, 1.0)
        bar = vtkScalarBarActor()
        bar.SetLookupTable(scalar_bar['lut'])
        bar.SetTitle(scalar_bar.get('title', ''))
        bar.SetNumberOfLabels(5)
        bar.SetLabelFormat('%.0f')
        bar.SetPosition(0.1, 0.08)
        bar.SetWidth(0.55)
        bar.SetHeight(0.84)
        bar.UnconstrainedFontSizeOn()
        bar.GetTitleTextProperty().SetFontSize(13)
        bar.GetLabelTextProperty().SetFontSize(12)
        bar.GetTitleTextProperty().ItalicOff()
        bar.GetLabelTextProperty().ItalicOff()
        ren.AddViewProp(bar)
        win.AddRenderer(ren)
        keep += [ren, bar]
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    w = vtkPNGWriter()
    w.SetFileName(path)
    w.SetInputConnection(grab.GetOutputPort())
    w.Write()
    win.Finalize()
    return path


def error_panels(results, titles, vmax):
    """One panel per tracking result (final mesh coloured by its vertex error)."""
    lut = error_lut(vmax)
    panels = []
    for r, title in zip(results, titles):
        poly = polydata(r['final'], r['tris'], {'Error': r['final_err']})
        panels.append(dict(poly=poly, title=title, scalars='Error', lut=lut, edges=True))
    return panels, lut


def compare(image, baseline, output_dir, threshold=0.15):
    """vtkTesting image comparison; a missing baseline fails. Returns (ok, message)."""
    from vtkmodules.vtkTestingRendering import vtkTesting
    if not os.path.isfile(baseline):
        return False, 'no baseline %s: LOOK at %s, then copy it there' % (baseline, image)
    testing = vtkTesting()
    for argument in ('-T', output_dir, '-V', baseline):
        testing.AddArgument(argument)
    if testing.RegressionTest(image, threshold) != vtkTesting.PASSED:
        return False, 'image %s differs from %s (see the diff in %s)' % (image, baseline,
                                                                       output_dir)
    return True, 'image matches %s' % baseline
