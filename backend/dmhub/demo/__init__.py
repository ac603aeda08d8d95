"""The demo project, organisations and one user per role (``dmhub demo``)."""
