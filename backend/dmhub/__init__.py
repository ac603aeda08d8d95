"""Disturbance Model Hub: micro-vibration test data, disturbance models, reviews and compliance."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("dmhub")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0.0.0+unknown"
