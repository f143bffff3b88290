"""Animations: the flip-book sheet (PNG), the movie as GIF, and optionally MP4.

Each distinct frame of an :class:`~bsviz.figures.description.Animation` is rendered once
(offscreen, in the process's one plotter at the scene's fixed size) and kept on the object,
so the sheet, the GIF and the MP4 of one build share the renders.
Files are written through :func:`bsviz.files.write_atomically`.

GIF: frames in ``sequence`` order, ``duration_ms`` each, ``loop`` (0 = forever). GIF encoders
(Pillow's too) store two identical consecutive frames as one frame of twice the duration, so a
forward-then-back sequence 0..20, 20..0 is stored as 41 frames with frame 20 shown 200 ms:
on screen exactly the 42 × 100 ms of Hovey's GIFs.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from bsviz.errors import BsvizError
from bsviz.figures.description import Animation

SHEET_GAP = 6  # pixels between flip-book panels (the page shows thin gaps)
CELL_PAD = 10  # white pixels kept around the drawing in each flip-book cell


def frame_images(animation: Animation) -> list[np.ndarray]:
    """RGB images (h, w, 3) of every distinct frame, rendered once per animation object (in the
    current theme: the themed copy is kept on the original, so the sheet and GIF share it)."""
    from bsviz.figures.theming import themed_content

    animation = themed_content(animation)
    cached = getattr(animation, "_images", None)
    if cached is not None and len(cached) == len(animation.frames):
        return cached
    from bsviz.figures.description import View3D

    if all(isinstance(scene.view, View3D) for scene in animation.frames):
        from bsviz.render.scene3d import frame_images_3d

        images = frame_images_3d(list(animation.frames))
    else:
        from bsviz.render.scene import scene_image

        images = [scene_image(scene) for scene in animation.frames]
    animation._images = images
    return images


def _px(n: float) -> int:
    """``n`` logical pixels at the current ``--scale``."""
    from bsviz.figures import style

    return int(round(n * style.SCALE))


def content_box(images, pad: int | None = None) -> tuple[int, int, int, int]:
    """(top, bottom, left, right) of the union of the images' pixels that differ from the
    background (white, or the dark theme's), ``pad`` wider (default :data:`CELL_PAD` at the
    current scale; clipped to the image): one box for every panel, so the panels stay aligned
    frame to frame."""
    from bsviz.render.scene import background_rgb

    pad = _px(CELL_PAD) if pad is None else pad
    bg = np.array(background_rgb(), dtype=np.int16)
    h, w = images[0].shape[:2]
    ink = np.zeros((h, w), dtype=bool)
    for img in images:
        ink |= np.any(np.abs(img[..., :3].astype(np.int16) - bg) > 5, axis=-1)
    rows, cols = np.flatnonzero(ink.any(axis=1)), np.flatnonzero(ink.any(axis=0))
    if not len(rows):
        return 0, h, 0, w
    return (
        max(int(rows[0]) - pad, 0),
        min(int(rows[-1]) + 1 + pad, h),
        max(int(cols[0]) - pad, 0),
        min(int(cols[-1]) + 1 + pad, w),
    )


def cropped(images: list[np.ndarray], pad: int | None = None) -> list[np.ndarray]:
    """The images cut to the one box holding the drawing of all of them (:func:`content_box`),
    so they stay aligned; images of different sizes are returned as they are."""
    if len({i.shape for i in images}) != 1:
        return list(images)
    top, bottom, left, right = content_box(images, pad)
    return [i[top:bottom, left:right] for i in images]


def sheet_image(animation: Animation) -> np.ndarray:
    """The printed flip-book: the ``sheet`` frames in rows of ``sheet_cols``, thin grey gaps.

    Each frame is cropped to the box that holds the drawing of every chosen frame (plus
    ``CELL_PAD``), so the panels fill their cells instead of half their width being margin.
    """
    from bsviz.figures import style

    images = frame_images(animation)
    chosen = cropped([images[k] for k in animation.sheet])
    h = max(i.shape[0] for i in chosen)
    w = max(i.shape[1] for i in chosen)
    cols = animation.sheet_cols
    rows = -(-len(chosen) // cols)
    g = _px(SHEET_GAP)
    gap = 200 if style.THEME == "light" else 80  # thin grey gaps, a step off the background
    sheet = np.full((rows * h + (rows + 1) * g, cols * w + (cols + 1) * g, 3), gap, np.uint8)
    for k, img in enumerate(chosen):
        r, c = divmod(k, cols)
        y, x = g + r * (h + g), g + c * (w + g)
        sheet[y : y + img.shape[0], x : x + img.shape[1]] = img[..., :3]
    return sheet


def render_sheet(animation: Animation, path) -> None:
    """Write the flip-book sheet as the PNG ``path``."""
    from PIL import Image

    Image.fromarray(sheet_image(animation)).save(path, format="PNG")


def render_gif(animation: Animation, path) -> None:
    """Write the movie as an animated GIF: ``sequence`` order, ``duration_ms`` a frame, each
    frame cropped like the flip-book cells (to the box of the drawing of every frame)."""
    from PIL import Image

    images = cropped(frame_images(animation))
    frames = [Image.fromarray(np.ascontiguousarray(images[k])) for k in animation.sequence]
    # one shared adaptive palette keeps colours steady from frame to frame
    palette = frames[0].quantize(colors=255, method=Image.Quantize.MEDIANCUT)
    frames = [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
    frames[0].save(
        path,
        format="GIF",
        save_all=True,
        append_images=frames[1:],
        duration=animation.duration_ms,
        loop=animation.loop,
        optimize=False,
        disposal=1,
    )


def render_mp4(animation: Animation, path, fps: float | None = None) -> None:
    """Write the movie as MP4 (H.264) through imageio-ffmpeg (``pip install bsviz[movie]``)."""
    try:
        import imageio.v2 as imageio
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        raise BsvizError(
            "--movie needs imageio-ffmpeg: pip install 'bsviz[movie]' (or imageio-ffmpeg)"
        ) from None
    images = frame_images(animation)
    fps = fps or 1000.0 / animation.duration_ms
    writer = imageio.get_writer(
        str(path), format="FFMPEG", mode="I", fps=fps, codec="libx264", macro_block_size=2
    )
    try:
        for k in animation.sequence:
            writer.append_data(images[k])
    finally:
        writer.close()


def write_animation_files(animation: Animation, png_path, movie: bool = False) -> list[Path]:
    """Beside the sheet ``png_path``: the GIF (its .gif sibling) and, if asked, the .mp4."""
    from bsviz.files import write_atomically

    png_path = Path(png_path)
    written = []
    gif = png_path.with_suffix(".gif")
    write_atomically(gif, lambda tmp: render_gif(animation, tmp))
    written.append(gif)
    if movie:
        mp4 = png_path.with_suffix(".mp4")
        write_atomically(mp4, lambda tmp: render_mp4(animation, tmp))
        written.append(mp4)
    return written
