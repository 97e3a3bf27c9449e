"""strokes-paint: Haeberli's interactive technique, painting over a photo with the cursor in the browser."""

import click

from strokefmt.cli import history_line, read_whole, seed_option, tool
from strokefmt.format.limits import MAX_PHOTO_PIXELS

NAME = "strokes-paint"


@tool(NAME, examples="""
strokes-paint photo.jpg -o painting.strokes --open        # paint in the browser; Save writes painting.strokes
img2strokes photo.jpg -o start.strokes && strokes-paint photo.jpg start.strokes -o painting.strokes
strokes-paint photo.jpg --replay events.json -o again.strokes --seed 3   # the same strokes, no browser
""")
@click.argument("photo", metavar="PHOTO")
@click.argument("base", metavar="[IN]", required=False)
@click.option("-o", "--output", required=True, metavar="FILE", help="The painting Save writes (atomically).")
@click.option("--port", type=click.IntRange(0, 65535), default=8765, show_default=True,
              help="Port on 127.0.0.1 (0: any free one).")
@click.option("--open", "open_browser", is_flag=True, help="Open the page in the default browser.")
@click.option("--record", default=None, metavar="EVENTS.json", help="Write the session's events here on each save.")
@click.option("--replay", default=None, metavar="EVENTS.json",
              help="Apply recorded events to the photo and write -o, without a server or a browser.")
@seed_option
def main(photo, base, output, port, open_browser, record, replay, seed):
    """Serve a page on 127.0.0.1 where you paint over PHOTO with the pointer (mouse, pen, touch), as in
    Haeberli's paper: each move samples the photo under the cursor and scatters strokes of its colour
    around it, big when you move fast and small when you move slowly or linger; their direction follows
    your motion (tracking), a gesture made with the middle button, or the photo's gradient.  IN, a painting,
    is painted over.  Save (the button, Ctrl+S, and leaving the page) writes -o with its history line.

    Keys: Ctrl+S save, Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo, ArrowUp / ArrowDown bigger / smaller
    strokes (size mode: keys), I show or hide the photo; drag with the middle button to set the gesture
    direction.  The page binds 127.0.0.1 only and refuses requests from other origins and hosts.
    """
    import json

    from strokefmt.imaging.imageio import load_photo
    from strokefmt.methods.haeberli.interactive import Session, read_events
    from strokefmt.methods.haeberli.interactive import replay as replay_events

    pixels = load_photo(photo, MAX_PHOTO_PIXELS)[..., :3]
    base_painting = read_whole(base) if base else None
    line = history_line(NAME)

    def save(painting, events):
        from strokefmt.format.atomic import AtomicOutput
        from strokefmt.format.stream import encode
        painting.header.add_history(line)
        painting.header.meta["source"] = photo
        with AtomicOutput(output) as f:
            f.write(encode(painting.header, painting.strokes))
        if record:
            with AtomicOutput(record) as f:
                f.write(json.dumps(events).encode())

    if replay:
        events = read_events(replay)
        session = replay_events(pixels, events, seed=seed, base=base_painting, name=replay)
        save(session.painting(), session.events)
        return
    _serve(Session(pixels, seed=seed, base=base_painting), save, port, open_browser)


def _serve(session, save, port, open_browser):
    import signal
    import sys

    from strokefmt.format.errors import StrokeError
    from strokefmt.methods.haeberli.server import PaintServer
    try:
        server = PaintServer(session, save, port)
    except OSError as exc:
        raise StrokeError("io", f"cannot listen on 127.0.0.1:{port}: {exc.strerror or exc}") from None
    url = f"http://127.0.0.1:{server.port}/"
    signal.signal(signal.SIGTERM, _interrupt)  # a kill saves too, as Ctrl+C does
    server.start()
    try:
        if open_browser:
            import webbrowser
            webbrowser.open(url)
        click.echo(f"strokes-paint: painting at {url} (Ctrl+C saves and quits)", err=True)
        server.serve()
    except KeyboardInterrupt:
        pass
    finally:
        count = server.save()  # on quit
        server.close()
        print(f"strokes-paint: saved {count} strokes", file=sys.stderr)


def _interrupt(signum, frame):
    raise KeyboardInterrupt
