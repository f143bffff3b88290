"""The mathtext cache shared by every matplotlib renderer of the process (build speed)."""

import numpy as np
import pytest

pytestmark = pytest.mark.render  # the whole module draws (not imported by make test-fast)

LABEL = r"$N_{17,3}^{\prime}(t)$ shared"  # a label no figure uses


def _draw(text: str) -> np.ndarray:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(2, 1), dpi=100)
    canvas = FigureCanvasAgg(fig)
    fig.text(0.1, 0.4, text, fontsize=14)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba()).copy()


def test_two_figures_parse_a_math_label_once_and_draw_the_same_pixels():
    from matplotlib.mathtext import MathTextParser

    from bsviz.render.mathtext_cache import share_parses

    share_parses()
    share_parses()  # once is enough; twice changes nothing
    info = MathTextParser._parse_cached.cache_info
    before = info().misses
    first, second = _draw(LABEL), _draw(LABEL)  # two figures: two renderers, two parsers
    assert info().misses - before == 1
    assert np.array_equal(first, second)


def test_a_shared_parse_is_the_one_matplotlib_computes():
    from matplotlib.font_manager import FontProperties
    from matplotlib.mathtext import MathTextParser

    from bsviz.render.mathtext_cache import share_parses

    share_parses()
    parser = MathTextParser("agg")
    prop = FontProperties(size=13)
    shared = parser.parse(LABEL, 100, prop)
    plain = MathTextParser._parse_cached.__wrapped__(
        MathTextParser("agg"), LABEL, 100, prop.copy(), True, shared_flags()
    )
    assert shared[:5] == plain[:5]  # offsets, width, height, depth
    assert np.array_equal(np.asarray(shared.image), np.asarray(plain.image))


def shared_flags():
    from matplotlib.backends import backend_agg

    return backend_agg.get_hinting_flag()
