"""Writing rendered frames as a video file through PyAV (FFmpeg), atomically.

MP4 holds H.264 (yuv420p, CRF 18: visually lossless, plays everywhere),
WebM holds VP9, MKV and MOV H.264; GIF is for the web (a 256-colour palette,
made by FFmpeg per frame).  The file is written under a temporary name beside
the target and renamed when the last frame is in, so an interrupted render
leaves no half-written video.
"""

from __future__ import annotations

import os

import numpy as np

from strokefmt.format.atomic import CommitOnSuccess, publish, resolve_target, temporary_beside
from strokefmt.format.errors import StrokeError

#: x264 at CRF 18 (visually lossless).  Without MB-tree: with it x264's bytes varied from run to run for
#: the same frames (3 files in 20 runs, measured; none in 20 without), and the same strokes must give the
#: same video.  It costs a few per cent of file size.  Preset "faster": on a painted 1080p clip it encodes in
#: 0.58 of "medium"'s time (one encoder thread is most of a painted video's render) at 0.4 dB less PSNR
#: (41.0 against 41.4) and the same size; "veryfast" would cost 1.1 dB and 7 % more bytes.
X264 = {"crf": "18", "preset": "faster", "x264-params": "mbtree=0"}

#: extension: (container format, codec, pixel format, codec options)
CONTAINERS = {
    ".mp4": ("mp4", "libx264", "yuv420p", X264),
    ".mkv": ("matroska", "libx264", "yuv420p", X264),
    ".mov": ("mov", "libx264", "yuv420p", X264),
    ".webm": ("webm", "libvpx-vp9", "yuv420p", {"crf": "30", "b": "0", "row-mt": "1"}),
    ".gif": ("gif", "gif", "rgb8", {}),
}


def is_video(path: str) -> bool:
    return os.path.splitext(path)[1].lower() in CONTAINERS


class VideoWriter(CommitOnSuccess):
    """Frames (h, w, 3) uint8 sRGB in, one video file out.

    Parameters
    ----------
    path : str
    width, height : int
        Frame size; H.264 and VP9 need even sizes, so an odd last row or
        column is repeated.
    fps : float
    """

    def __init__(self, path: str, width: int, height: int, fps: float = 25.0):
        import av

        ext = os.path.splitext(path)[1].lower()
        if ext not in CONTAINERS:
            raise StrokeError("usage", f"cannot tell the video format from {path!r}: use one of "
                                       f"{', '.join(sorted(CONTAINERS))}")
        fmt, codec, pix_fmt, options = CONTAINERS[ext]
        self.real, self.special = resolve_target(path)
        self.path, self.width, self.height = path, width, height
        self.even = pix_fmt == "yuv420p"
        self.tmp = temporary_beside(self.real, ext, self.special)
        try:
            # bitexact: no encoder version strings or random segment ids, so the same frames give the same bytes
            self.container = av.open(self.tmp, mode="w", format=fmt, options={"fflags": "+bitexact"})
            from fractions import Fraction  # (here: 3 ms of every render's start-up)

            rate = Fraction(fps).limit_denominator(1001)
            self.stream = self.container.add_stream(codec, rate=rate)
            self.stream.width = width + (width % 2 if self.even else 0)
            self.stream.height = height + (height % 2 if self.even else 0)
            self.stream.pix_fmt = pix_fmt
            if self.even:
                cc = self.stream.codec_context
                cc.colorspace = cc.color_primaries = cc.color_trc = 1  # BT.709
                cc.color_range = 1  # limited
            self.stream.time_base = 1 / rate
            # One encoder thread: x264's bytes depend on its thread count, and a video must not depend on
            # the machine; the frames render in parallel, the encoder is the cheap part.
            self.stream.options = {**options, "threads": "1", "flags": "+bitexact"}
        except Exception as exc:  # FFmpeg's errors come in many types
            self.discard()
            raise StrokeError("io", f"cannot write video: {exc}", path) from None
        self.av = av
        self.count = 0

    def write(self, rgb: np.ndarray) -> None:
        """Add one frame, (height, width, 3) uint8."""
        if self.even:
            if rgb.shape[0] % 2:
                rgb = np.concatenate([rgb, rgb[-1:]], axis=0)
            if rgb.shape[1] % 2:
                rgb = np.concatenate([rgb, rgb[:, -1:]], axis=1)
        if self.even:
            frame = self.av.VideoFrame.from_ndarray(rgb_to_yuv420p(rgb), format="yuv420p")
            frame.colorspace, frame.color_range = 1, 1  # BT.709, limited ("TV") range
        else:
            frame = self.av.VideoFrame.from_ndarray(np.ascontiguousarray(rgb), format="rgb24")
        frame.pts = self.count
        self.count += 1
        for packet in self.stream.encode(frame):
            self.container.mux(packet)

    def commit(self) -> None:
        for packet in self.stream.encode():
            self.container.mux(packet)
        self.container.close()
        publish(self.tmp, self.real, self.special)

    def discard(self) -> None:
        try:
            if getattr(self, "container", None) is not None:
                self.container.close()
        except Exception:
            pass
        if os.path.exists(self.tmp):
            os.unlink(self.tmp)


def frame_rgb8(premultiplied: np.ndarray, blend: str) -> np.ndarray:
    """A rendered frame (premultiplied RGBA float) as 8-bit sRGB over black: a video has no alpha.

    The same values as strokefmt.imaging.imageio.encode_pixels with the alpha
    multiplied back in, in one compiled pass (the numpy version took a third
    of a 1080p frame's time).
    """
    from strokefmt.imaging.srgb8 import encode_over_black
    return encode_over_black(premultiplied, linear=blend == "linear")


def rgb_to_yuv420p(rgb: np.ndarray) -> np.ndarray:
    """BT.709 limited-range Y'CbCr 4:2:0 of even-sized sRGB ``rgb``, planes stacked as FFmpeg's yuv420p.

    Done here rather than by FFmpeg's swscale, whose output varied from run to
    run (its fast paths depend on the buffer's alignment), so that the same
    strokes always give the same video: by the compiled kernel
    (strokefmt/kernels/csrc/yuv.c) when it is built, else by
    :func:`rgb_to_yuv420p_numpy`, which it follows to within one level.
    """
    try:
        from strokefmt.kernels import _native, threads
    except ImportError:
        return rgb_to_yuv420p_numpy(rgb)
    h, w = rgb.shape[:2]
    out = np.empty((h * 3 // 2, w), np.uint8)
    _native.yuv420p(np.ascontiguousarray(rgb, np.uint8), out, h, w, threads())
    return out


def rgb_to_yuv420p_numpy(rgb: np.ndarray) -> np.ndarray:
    """:func:`rgb_to_yuv420p` in numpy."""
    h, w = rgb.shape[:2]
    v = rgb.astype(np.float32) / 255
    y = 0.2126 * v[..., 0] + 0.7152 * v[..., 1] + 0.0722 * v[..., 2]
    cb = (v[..., 2] - y) / 1.8556
    cr = (v[..., 0] - y) / 1.5748
    def half(c):
        return c.reshape(h // 2, 2, w // 2, 2).mean(axis=(1, 3))
    planes = [np.round(16 + 219 * y), np.round(128 + 224 * half(cb)), np.round(128 + 224 * half(cr))]
    out = np.empty((h * 3 // 2, w), np.uint8)
    out[:h] = np.clip(planes[0], 0, 255)
    chroma = out[h:].reshape(2, -1)  # the Cb plane, then the Cr plane, each (h/2) x (w/2)
    chroma[0] = np.clip(planes[1], 0, 255).reshape(-1)
    chroma[1] = np.clip(planes[2], 0, 255).reshape(-1)
    return out


def read_frames(path: str):
    """Yield the frames of a video as (h, w, 3) uint8 sRGB arrays, and its frame rate first.

    The first value yielded is the frame rate (float); then the frames.
    """
    import av

    try:
        container = av.open(path)
    except FileNotFoundError:
        raise StrokeError("io", "no such file", path) from None
    except Exception as exc:
        raise StrokeError("io", f"cannot decode video: {_reason(exc)}", path) from None
    with container:
        if not container.streams.video:
            raise StrokeError("io", "no video stream in this file", path)
        stream = container.streams.video[0]
        stream.thread_type = "AUTO"
        yield float(stream.average_rate or stream.base_rate or 25)
        try:
            for frame in container.decode(stream):
                yield frame.to_ndarray(format="rgb24")
        except Exception as exc:
            raise StrokeError("io", f"cannot decode video: {_reason(exc)}", path) from None


def _reason(exc) -> str:
    """FFmpeg's words for a PyAV error, without its errno and the call it came from."""
    return getattr(exc, "strerror", None) or str(exc)
