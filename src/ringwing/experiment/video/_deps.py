"""The optional packages of the video tracker, imported on use with the extra that brings them."""

from __future__ import annotations

import importlib

from ...errors import MissingExtra

#: Module -> the distribution that provides it (what the message tells the user to install).
PROVIDERS = {"cv2": "opencv-python-headless", "av": "av (PyAV)"}


def require(module: str):
    """Import ``module`` (``"cv2"`` or ``"av"``) or say which extra provides it.

    Raises
    ------
    RuntimeError
        ``video tracking needs opencv-python-headless: pip install "ringwing[video]"``.
    """
    try:
        return importlib.import_module(module)
    except ImportError:
        raise MissingExtra(
            f'video tracking needs {PROVIDERS[module]}: pip install "ringwing[video]"'
        ) from None
