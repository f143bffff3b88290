"""Depth peeling is switched on per figure: the shared plotter of the next figure is unpeeled."""

import pytest

pytestmark = pytest.mark.render  # the whole module draws (not imported by make test-fast)


def _translucent_passes(plotter):
    from bsviz.render.peeling import _render_steps

    return [steps.GetTranslucentPass() for steps in _render_steps(plotter)]


def test_the_figure_after_a_peeled_one_gets_the_plotter_unpeeled():
    from vtkmodules.vtkRenderingOpenGL2 import vtkDualDepthPeelingPass

    from bsviz.render.peeling import enable_peeling
    from bsviz.render.primitives import shared_plotter

    plotter = shared_plotter((300, 200))
    own = _translucent_passes(plotter)
    assert own and not any(isinstance(p, vtkDualDepthPeelingPass) for p in own)
    enable_peeling(plotter)
    peeled = _translucent_passes(plotter)
    assert all(isinstance(p, vtkDualDepthPeelingPass) for p in peeled)
    assert plotter.renderer.GetUseDepthPeeling()

    again = shared_plotter((300, 200))  # the next figure
    assert again is plotter
    assert not again.renderer.GetUseDepthPeeling()
    assert [p.GetClassName() for p in _translucent_passes(again)] == [p.GetClassName() for p in own]
    enable_peeling(again)  # its peeling passes are kept, not made again
    assert [id(p) for p in _translucent_passes(again)] == [id(p) for p in peeled]
