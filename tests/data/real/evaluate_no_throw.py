"""How often the tracker reports a track on real footage that holds no thrown object (issue 15).

A track of nothing is worse than no track: on a clip without a thrown object ``track`` must
raise :class:`~ringwing.experiment.video.NoObjectFound` ('no thrown object found' or 'no moving
object found'; ``track-video`` exits 2 with that one line).  This script tracks each video given
whole, and cut into every 30-frame range (starting every 15 frames) and every 12-frame range
(one after another), the lengths of the clips a user tracks, and prints each outcome and the
count of ranges that gave a track.  The footage used (docs/video.md, 'No thrown object'): OpenCV's
sample videos as Debian's ``opencv-doc`` 4.6.0+dfsg-12 ships them (``apt-get download opencv-doc``,
``dpkg -x``, ``usr/share/doc/opencv-doc/examples/data``): ``Megamind.avi`` and
``Megamind_bugy.avi`` (a studio's film trailer, not shipped here: Debian's copyright file
has no notice of its own for it, only the project's ``Files: *``), ``vtest.avi`` and
``tree.avi`` (Apache-2.0).  Files that are not there are skipped.

    python tests/data/real/evaluate_no_throw.py FOLDER [NAME ...]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

NAMES = ("Megamind.avi", "Megamind_bugy.avi", "vtest.avi", "tree.avi")


def ranges(count: int):
    """The whole clip, every 30 frames from every 15th, every 12 frames one after another."""
    yield 0, count - 1
    for length, step in ((30, 15), (12, 12)):
        for start in range(0, count - length + 1, step):
            yield start, start + length - 1


def outcome(path: Path, start: int, end: int) -> tuple[bool, str]:
    """``(tracked, one line)`` for frames ``start`` to ``end`` of ``path``."""
    from ringwing.experiment import video

    try:
        result = video.track(path, start_frame=start, end_frame=end)
    except video.NoObjectFound as refusal:
        said = "no thrown object found" if "no thrown object" in str(refusal) else "no moving object found"
        return False, said
    except ValueError as error:  # refused as input (track-video: the same line, exit 2)
        return False, f"error: {error}"
    found = result.frame[result.found]
    return True, f"TRACK: {found.size} frames found, {found[0]} to {found[-1]}"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path)
    parser.add_argument("names", nargs="*", default=list(NAMES))
    args = parser.parse_args(argv)
    from ringwing.experiment import video

    for name in args.names:
        path = args.folder / name
        if not path.exists():
            print(f"{name}: not there, skipped")
            continue
        # the frames decoded (an AVI's header may count more: tree.avi says 444 and holds 68)
        count = sum(1 for _ in video.VideoReader(path).frames())
        tracked = total = 0
        for start, end in ranges(count):
            hit, line = outcome(path, start, end)
            tracked, total = tracked + hit, total + 1
            print(f"{name} frames {start}-{end}: {line}", flush=True)
        print(f"{name}: {tracked} of {total} ranges gave a track ({count} frames)", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
