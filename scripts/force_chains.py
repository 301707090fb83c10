"""Draws an exported specimen's force chains with ParaView (run by scripts/force-chains).

Usage: pvpython force_chains.py STEM OUT.png
STEM is DIR/specimens/SET.INDEX.SPECIMEN as `jamanalyze --export` wrote it: STEM.vtu (grains),
STEM.contacts.vtu (one line per contact) and STEM.box.vtu (the cell). The grains are drawn as
pale translucent spheres, each contact of the strong network (normal force above the mean,
Radjai et al., PRL 80:61, 1998) as a tube whose radius and colour grow with its normal force, and
the cell as its outline.
"""
import sys

from paraview import servermanager

from paraview.simple import (CellDatatoPointData, ColorBy, ExtractSurface, GetActiveViewOrCreate,
                             GetColorTransferFunction, GetScalarBar, Glyph, ResetCamera,
                             SaveScreenshot, Show, Threshold, Tube, XMLUnstructuredGridReader)

stem, out = sys.argv[1], sys.argv[2]
view = GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
try:  # ParaView 5.10 and later draw the background from a palette unless told otherwise
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

grains = XMLUnstructuredGridReader(FileName=[stem + ".vtu"])
spheres = Glyph(Input=grains, GlyphType="Sphere")
spheres.ScaleArray = ["POINTS", "radius"]
spheres.ScaleFactor = 2.0
spheres.GlyphMode = "All Points"
spheres.GlyphType.ThetaResolution = 16
spheres.GlyphType.PhiResolution = 16
shown = Show(spheres, view)
ColorBy(shown, None)
shown.DiffuseColor = [0.80, 0.80, 0.82]
shown.Opacity = 0.08


contacts = XMLUnstructuredGridReader(FileName=[stem + ".contacts.vtu"])
contacts.UpdatePipeline()
forces = servermanager.Fetch(contacts).GetCellData().GetArray("normal_force")
mean = sum(forces.GetValue(k) for k in range(forces.GetNumberOfTuples())) / max(
    1, forces.GetNumberOfTuples())
largest = forces.GetRange()[1]
grains.UpdatePipeline()
diameter = 2.0 * grains.PointData["radius"].GetRange()[1]
strong = Threshold(Input=contacts)
strong.Scalars = ["CELLS", "normal_force"]
try:  # ParaView 5.10 and later
    strong.LowerThreshold, strong.UpperThreshold = mean, largest
except AttributeError:
    strong.ThresholdRange = [mean, largest]
# A tube's radius follows point scalars: each line's two ends take its cell's values.
tubes = Tube(Input=ExtractSurface(Input=CellDatatoPointData(Input=strong)))
tubes.Scalars = ["POINTS", "normal_force"]
tubes.VaryRadius = "By Scalar"
tubes.Radius = 0.03 * diameter
tubes.RadiusFactor = 5.0
tubes.NumberofSides = 10
chains = Show(tubes, view)
ColorBy(chains, ("POINTS", "normal_force"))
colours = GetColorTransferFunction("normal_force")
colours.ApplyPreset("Inferno (matplotlib)", True)
colours.InvertTransferFunction()
colours.RescaleTransferFunction(mean, largest)
chains.SetScalarBarVisibility(view, True)
bar = GetScalarBar(colours, view)
bar.Title = "normal force [N] (above the mean)"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
bar.TitleFontSize = bar.LabelFontSize = 12
bar.ScalarBarLength = 0.3

box = XMLUnstructuredGridReader(FileName=[stem + ".box.vtu"])
outline = Show(box, view)
outline.SetRepresentationType("Outline")
outline.AmbientColor = outline.DiffuseColor = [0.2, 0.2, 0.2]

view.CameraPosition = [2.2, -1.6, 1.3]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
ResetCamera(view)
SaveScreenshot(out, view, ImageResolution=[960, 720])
print(f"force_chains: wrote {out}")
