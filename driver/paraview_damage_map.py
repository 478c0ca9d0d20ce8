"""Renders the damage map of a finished sphfrac run with ParaView (5.11, Debian's paraview):
the last snapshot of RUN_DIR/particles.xdmf through ParaView's Xdmf3 reader, particles as
points coloured by damage (0..1) in their current positions, viewed along z, to OUT_PNG.
Usage: pvbatch driver/paraview_damage_map.py RUN_DIR OUT_PNG [FIELD]
FIELD is any attribute the XDMF lists (default damage; crack_type or
tensile_crack_time_s are others). Needs no display: pvbatch renders off screen."""
import os
import sys

from paraview import simple as pv

run_dir, out_png = sys.argv[1:3]
field = sys.argv[3] if len(sys.argv) > 3 else "damage"
xdmf = os.path.join(run_dir, "particles.xdmf")
if not os.path.exists(xdmf):
    sys.exit(f"{xdmf} does not exist: is {run_dir} a sphfrac output folder?")

reader = pv.Xdmf3ReaderS(registrationName="particles", FileName=[xdmf])
times = reader.TimestepValues
last_time = times[-1] if isinstance(times, (list, tuple)) else times
reader.UpdatePipeline(last_time)
if field not in reader.PointData.keys():
    sys.exit(f"the XDMF has no point field {field!r}; it has {sorted(reader.PointData.keys())}")

view = pv.CreateRenderView()
view.ViewSize = [800, 1300]
view.ViewTime = last_time
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
view.UseColorPaletteForBackground = 0
display = pv.Show(reader, view)
display.SetRepresentationType("Points")
display.PointSize = 3.0
pv.ColorBy(display, ("POINTS", field))
lut = pv.GetColorTransferFunction(field)
if field == "damage":
    lut.RescaleTransferFunction(0.0, 1.0)
else:
    display.RescaleTransferFunctionToDataRange(False, True)
lut.ApplyPreset("Rainbow Uniform", True)
bar = pv.GetScalarBar(lut, view)
bar.Title = field
bar.ComponentTitle = ""
bar.AutomaticLabelFormat = 0
bar.LabelFormat = bar.RangeLabelFormat = "%-#.2g"
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
display.SetScalarBarVisibility(view, True)
view.InteractionMode = "2D"
pv.ResetCamera(view)
view.CameraPosition = [*view.CameraFocalPoint[:2], view.CameraFocalPoint[2] + 1.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
pv.ResetCamera(view)
pv.SaveScreenshot(out_png, view, ImageResolution=[800, 1300])
print(f"{out_png}: {field} at t = {last_time:.6g} s")
