"""The command line run in-process, as the tests of ``app.cli`` call it."""

from app.cli import main


def run(capsys, *args):
    """The exit status, stdout and stderr of ``freerot`` given ``args``."""
    status = main(list(args))
    captured = capsys.readouterr()
    return status, captured.out, captured.err
