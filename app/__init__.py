"""The freerot desktop app, command line and off-screen renderer.

Only :mod:`app.cli` is imported by the ``freerot`` command; the Qt and
pyvista modules are imported when a subcommand needs them.
"""
