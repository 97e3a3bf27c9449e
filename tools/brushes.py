"""strokes-brushes: brush libraries for example-based painting."""

import click

from strokefmt.cli import seed_option, tool
from strokefmt.format.limits import MAX_IMAGE_PIXELS

NAME = "strokes-brushes"


@tool(NAME, examples="""
strokes-brushes starry_night.jpg -o starry/           # brushes cut from the painting, by class
strokes-brushes starry_night.jpg -o starry/ --per-class 40 --variants 2
strokes-brushes --builtin -o bristles/                 # the procedural bristle brushes
strokes-brushes --gimp confetti.gih --gimp pencil.gbr -o gimp/   # GIMP brushes, one class a file
strokes-brushes --list starry/
""")
@click.argument("painting", required=False)
@click.option("-o", "--output", metavar="DIR", default=None, help="Library folder to write.")
@click.option("--builtin", is_flag=True, help="Write the built-in procedural bristle brushes instead.")
@click.option("--gimp", "gimp_files", multiple=True, metavar="FILE",
              help="Import a GIMP brush (.gbr) or image hose (.gih) instead (repeatable; a class each).")
@click.option("--list", "list_folder", metavar="DIR", default=None, help="List the library in DIR.")
@click.option("--per-class", type=click.IntRange(min=1), default=24, show_default=True,
              help="At most this many brushes of each class.")
@click.option("--classes", "max_classes", type=click.IntRange(min=1), default=5, show_default=True,
              help="At most this many classes (the painting's largest regions).")
@click.option("--labels", default=None, metavar="IMAGE",
              help="The painting's classes as a label image (each colour a class) instead of its regions.")
@click.option("--variants", type=click.IntRange(min=0), default=2, show_default=True,
              help="Deformed copies of each brush (a free-form deformation of a control mesh).")
@seed_option
def main(painting, output, builtin, gimp_files, list_folder, per_class, max_classes, labels, variants, seed):
    """Make a brush library from the example PAINTING: find its brush marks
    (elongated strokes of one colour whose texture runs along them), cut each
    out with a soft alpha, turn it to lie along x and group it by the region
    of the painting it comes from.  A library is a folder of PNGs with an
    index.json; img2strokes --method guo paints with it and
    strokes-render finds its brushes with --brushes DIR."""
    from strokefmt.format.errors import StrokeError
    from strokefmt.methods.guo import brushes as lib
    from strokefmt.methods.guo import gimp
    from strokefmt.methods.guo import library_files as files

    modes = sum([painting is not None, builtin, bool(gimp_files), list_folder is not None])
    if modes != 1:
        raise StrokeError("usage", "give one of PAINTING, --builtin, --gimp FILE or --list DIR")
    if list_folder is not None:
        library = files.read_library(list_folder)
        for c in library.classes:
            click.echo(f"class {c['id']}  {c.get('name', '')}  L*a*b* {c.get('lab')}  height {c.get('y')}  "
                       f"{len(library.of_class(c['id']))} brushes")
        for b in library.brushes:
            h, w = b.image.shape[:2]
            click.echo(f"{b.name}  class {b.klass}  {w} x {h}  aspect {b.aspect:.2f}")
        return
    if output is None:
        raise StrokeError("usage", "give -o DIR: the library folder to write")
    if builtin:
        library = lib.builtin_library()
    elif gimp_files:
        found, classes = [], []
        for k, path in enumerate(gimp_files):
            one = gimp.import_gimp(path)
            for b in one.brushes:
                b.klass = k
            found += one.brushes
            classes.append({**one.classes[0], "id": k})
        library = lib.Library(found, classes)
    else:
        from strokefmt.imaging.imageio import load_image
        img = load_image(painting, MAX_IMAGE_PIXELS)[..., :3]
        classes = None
        if labels is not None:
            from strokefmt.imaging.imageio import load_labels
            classes = load_labels(labels, MAX_IMAGE_PIXELS, img.shape[:2])
        try:
            library = lib.extract(img, per_class=per_class, max_classes=max_classes, classes=classes)
        except StrokeError as exc:
            raise StrokeError(exc.code, exc.message, exc.source or painting) from None
    if variants and not gimp_files:
        library = lib.with_variants(library, variants, seed)
    files.write_library(output, library)
    click.echo(f"{NAME}: {len(library.brushes)} brushes in {len(library.classes)} classes -> {output}", err=True)
