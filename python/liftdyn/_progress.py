"""The ``progress=`` keyword of the long calls (uncertainty, sobol, and the vectorised calls over many
designs): None or False for no reports, a callable ``progress(done, total)``, or True for a tqdm bar
when tqdm is installed and otherwise one line on stderr rewritten in place.

The engine calls the callable with the GIL held on the calling thread: at the start (done = 0), at
most every 0.1 s while it works, and at the end (done = total); done never decreases. An exception it
raises stops the work and is raised by the call. Ctrl-C raises KeyboardInterrupt within a fraction of
a second with or without a callable.
"""

import sys


class _StderrLine:
    """'label: done of total' on stderr, rewritten in place; a newline when closed."""

    def __init__(self, label):
        self._label = label
        self._shown = False

    def __call__(self, done, total):
        sys.stderr.write(f"\r{self._label}: {done} of {total}")
        sys.stderr.flush()
        self._shown = True

    def close(self):
        if self._shown:
            sys.stderr.write("\n")
            sys.stderr.flush()


class _TqdmBar:
    """A tqdm bar made at the first report (when the total is known)."""

    def __init__(self, tqdm, label):
        self._tqdm = tqdm
        self._label = label
        self._bar = None

    def __call__(self, done, total):
        if self._bar is None:
            self._bar = self._tqdm(total=total, desc=self._label)
        self._bar.update(done - self._bar.n)

    def close(self):
        if self._bar is not None:
            self._bar.close()


class reporting:
    """``with reporting(progress, label) as callback:`` the callback to pass to the engine (None for
    no reports); a bar or line of progress=True is closed when the block ends, also on an error."""

    def __init__(self, progress, label):
        self._shown = None  # the bar or line of progress=True
        if progress is None or progress is False:
            self._callback = None
        elif progress is True:
            try:
                from tqdm.auto import tqdm
            except ImportError:
                self._shown = _StderrLine(label)
            else:
                self._shown = _TqdmBar(tqdm, label)
            self._callback = self._shown
        elif callable(progress):
            self._callback = progress
        else:
            raise TypeError(f"progress must be None, a bool or a callable(done, total), got "
                            f"{type(progress).__name__}")

    def __enter__(self):
        return self._callback

    def __exit__(self, *exc):
        if self._shown is not None:
            self._shown.close()
        return False
