"""A chart script's main(argv) run in this process, as its command line would run it (one
matplotlib start for all of a test file's cases): the exit status, stdout and stderr."""
import contextlib
import io


def run_main(main, argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(argv)
    return status, out.getvalue(), err.getvalue()
