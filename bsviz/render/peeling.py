"""Depth peeling of translucent patches under PyVista's SSAA pass, switched on and off per figure.

``plotter.enable_depth_peeling()`` only affects VTK's default rendering; once a render pass is set
(PyVista's SSAA), translucent geometry goes through the pass's render steps, whose translucent
step is replaced here by a dual depth peeling pass. The process's shared plotter
(:func:`bsviz.render.primitives.shared_plotter`) is given back unpeeled before its next figure
(:func:`disable_peeling`): its own translucent pass and settings, as a new plotter has them, so
a figure without translucency renders as in a fresh process and does not pay for the peeling
of a 3-D figure before it (measured: sederberg-5.17 0.53 s of CPU after hovey-5.7, 0.23 s
alone). Whether this machine peels at all is probed once per process: PyVista's probe opens a
window of its own at every call (≈0.05 s, 0.25 s under load).
"""

from __future__ import annotations

from vtkmodules.vtkRenderingOpenGL2 import (
    vtkDualDepthPeelingPass,
    vtkRenderStepsPass,
    vtkSequencePass,
    vtkTranslucentPass,
    vtkVolumetricPass,
)

PEELS = 8  # depth peeling layers for translucent patches
_PROBED: dict = {}


def peeling_supported() -> bool:
    """Whether this OpenGL peels (PyVista's probe, run once per process)."""
    if "ok" not in _PROBED:
        from pyvista.plotting.utilities.gl_checks import check_depth_peeling

        _PROBED["ok"] = bool(check_depth_peeling(PEELS, 0.0))
    return _PROBED["ok"]


def _render_steps(plotter) -> list:
    p = plotter.renderer.GetPass()
    while p is not None and not isinstance(p, vtkSequencePass):
        p = p.GetDelegatePass() if hasattr(p, "GetDelegatePass") else None
    if p is None:
        return []
    passes = p.GetPasses()
    items = [passes.GetItemAsObject(i) for i in range(passes.GetNumberOfItems())]
    return [s for s in items if isinstance(s, vtkRenderStepsPass)]


def enable_peeling(plotter) -> None:
    """Peel translucent geometry (:data:`PEELS` layers, occlusion ratio 0), under SSAA too, with
    what :meth:`pyvista.Plotter.enable_depth_peeling` sets; nothing to do when it already does.
    The peeling passes made for a plotter are kept on it and put back the next time (with the
    buffers they allocated)."""
    if getattr(plotter, "_bsviz_peeling", None):
        return
    ren = plotter.renderer
    if getattr(plotter, "_bsviz_unpeeled", None) is None:  # what the plotter had of its own
        own = (ren.GetUseDepthPeeling(), ren.GetMaximumNumberOfPeels(), ren.GetOcclusionRatio())
        plotter._bsviz_unpeeled = own
        plotter._bsviz_peels = []  # (render steps, its own translucent pass, the peeling pass)
        for steps in _render_steps(plotter):
            if not isinstance(steps.GetTranslucentPass(), vtkDualDepthPeelingPass):
                peel = vtkDualDepthPeelingPass()
                peel.SetTranslucentPass(vtkTranslucentPass())
                peel.SetVolumetricPass(vtkVolumetricPass())
                peel.SetMaximumNumberOfPeels(PEELS)
                peel.SetOcclusionRatio(0.0)
                plotter._bsviz_peels.append((steps, steps.GetTranslucentPass(), peel))
    if peeling_supported():
        ren.SetUseDepthPeeling(True)
        ren.SetMaximumNumberOfPeels(PEELS)
        ren.SetOcclusionRatio(0.0)
        plotter.render_window.AlphaBitPlanesOn()
    for steps, _, peel in plotter._bsviz_peels:
        steps.SetTranslucentPass(peel)
    ren.Modified()
    plotter._bsviz_peeling = True


def disable_peeling(plotter) -> None:
    """Undo :func:`enable_peeling`: the plotter's own translucent passes and settings back."""
    if not getattr(plotter, "_bsviz_peeling", None):
        return
    ren = plotter.renderer
    for steps, own, _ in plotter._bsviz_peels:
        steps.SetTranslucentPass(own)
    use, peels, ratio = plotter._bsviz_unpeeled
    ren.SetUseDepthPeeling(use)
    ren.SetMaximumNumberOfPeels(peels)
    ren.SetOcclusionRatio(ratio)
    ren.Modified()
    plotter._bsviz_peeling = False
