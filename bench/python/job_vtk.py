"""VTK 9.1 (Debian's python3-vtk9): the bunny read by vtkOBJReader, smooth vertex normals from
vtkPolyDataNormals, Phong interpolation with Shadelab's coefficients and one positional light,
rendered offscreen (Debian's VTK still needs an X server: the harness's Xvfb) and written by
vtkPNGWriter. A frame = Render() + read the pixels back into memory."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkIOGeometry import vtkOBJReader
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (registers the OpenGL render window)

import scene


def main(argv):
    args = scene.job_arguments(argv)
    w, h = args.width, args.height
    reader = vtkOBJReader()
    reader.SetFileName(scene.BUNNY)
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(reader.GetOutputPort())
    normals.SplittingOff()  # one normal per vertex, as Shadelab's crease 180
    normals.ComputePointNormalsOn()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetInterpolationToPhong()
    prop.SetColor(1, 1, 1)
    prop.SetAmbient(scene.KA * scene.AMBIENT)
    prop.SetDiffuse(scene.KD)
    prop.SetSpecular(scene.KS)
    prop.SetSpecularPower(scene.SHININESS)
    prop.BackfaceCullingOn()
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0, 0, 0)
    renderer.AutomaticLightCreationOff()
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPositional(True)
    light.SetConeAngle(180)  # a point light, not a spot
    light.SetPosition(*scene.LIGHT)
    light.SetFocalPoint(*scene.TARGET)
    renderer.AddLight(light)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*scene.EYE)
    camera.SetFocalPoint(*scene.TARGET)
    camera.SetViewUp(*scene.UP)
    camera.SetViewAngle(scene.FOV_DEG)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    # VTK's defaults otherwise, as a user gets them (8 samples of multisampling among them).
    window.SetSize(w, h)
    window.AddRenderer(renderer)
    camera.SetClippingRange(scene.NEAR, scene.FAR)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(args.out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    if args.frames:
        pixels = vtkUnsignedCharArray()

        def draw():
            window.Render()
            window.GetPixelData(0, 0, w - 1, h - 1, 0, pixels, 0)

        scene.print_frames(scene.frame_loop(draw, args.frames, args.warmup),
                           renderer=window.ReportCapabilities().split("OpenGL renderer string:")[-1]
                           .splitlines()[0].strip())


if __name__ == "__main__":
    main(sys.argv[1:])
