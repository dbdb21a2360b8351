"""Times the outlines of scikit-image's sample photographs: polygon_from_image (one part) and image_outlines (every part, with holes)."""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import fcgrasp

PHOTOS = [("horse", True), ("camera", True), ("coffee", False), ("astronaut", True), ("chelsea", False),
          ("coins", False), ("rocket", False), ("immunohistochemistry", False)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    import skimage.data

    print(f"{'photo':<22}{'pixels':>9}{'one part ms':>13}{'vertices':>10}{'all parts ms':>14}{'parts':>7}{'holes':>7}")
    for name, invert in PHOTOS:
        image = np.asarray(getattr(skimage.data, name)())
        if image.ndim == 3:
            image = image.mean(axis=2).astype(np.uint8)
        one, every = [], []
        for _ in range(args.repeat):
            t = time.perf_counter()
            vertices = fcgrasp.polygon_from_image(image, invert=invert)
            one.append(time.perf_counter() - t)
            t = time.perf_counter()
            parts = fcgrasp.image_outlines(image, invert=invert, min_area=100, holes=True)
            every.append(time.perf_counter() - t)
        holes = sum(len(p.holes) for p in parts)
        print(f"{name:<22}{image.size:>9}{statistics.median(one) * 1e3:>13.1f}{len(vertices):>10}"
              f"{statistics.median(every) * 1e3:>14.1f}{len(parts):>7}{holes:>7}")


if __name__ == "__main__":
    main()
