"""Copy the PNGs of a full run into Examples/experiments/results/ for RESULTS.md, reduced to an
adaptive 256-colour palette (PIL) so that each stays small (renderings under 200 KB).

    /usr/bin/python3 Examples/experiments/publish.py out/experiments
"""
import glob
import os
import sys

from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
LIMIT = 200 * 1024


def publish(src, dst=os.path.join(HERE, 'results')):
    os.makedirs(dst, exist_ok=True)
    for path in sorted(glob.glob(os.path.join(src, '*.png'))):
        out = os.path.join(dst, os.path.basename(path))
        img = Image.open(path).convert('RGB')
        colours = 256
        while True:
            img.quantize(colors=colours, method=Image.Quantize.MEDIANCUT).save(
                out, optimize=True)
            if os.path.getsize(out) <= LIMIT or colours <= 32:
                break
            colours //= 2
        print('%-45s %4d KB -> %4d KB (%d colours)' % (
            os.path.basename(path), os.path.getsize(path) // 1024,
            os.path.getsize(out) // 1024, colours))


if __name__ == '__main__':
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    publish(sys.argv[1])
