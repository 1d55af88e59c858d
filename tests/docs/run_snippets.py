"""Runs every code block of README.md and docs/*.md that claims to run (ctest docs.snippets_run).

A fenced block whose info string starts with `sh` or `python` is a claim that it runs; any other block
(no language, `cmake`, `cpp`, `text`, ...) is a listing. A claim is exempt only when the line before
its fence says why, as `<!-- snippet: not run: REASON -->` (installing packages, the scripts that run
this very suite). The blocks of one file run in order in one scratch directory, as a reader would type
them there: `sh` blocks with bash -euo pipefail, `liftdyn` on PATH, `build` and `data` reachable from the
scratch directory; `python` blocks in one interpreter namespace per file (a later block may use an
earlier one's names), with the built module on PYTHONPATH.

Usage: run_snippets.py SOURCE_DIR BUILD_DIR CLI [--no-python]
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile
import traceback
from pathlib import Path

FENCE = re.compile(r"^```\s*([A-Za-z0-9_+-]*)")
EXEMPT = re.compile(r"<!--\s*snippet:\s*not run:\s*(\S.*?)\s*-->")


def blocks(path):
    """(first line number, language, text, exemption reason or None) of each fenced block."""
    lines = path.read_text(encoding="utf-8").splitlines()
    found, i = [], 0
    while i < len(lines):
        match = FENCE.match(lines[i])
        if not match:
            i += 1
            continue
        language = match.group(1).lower()
        previous = lines[i - 1] if i > 0 else ""
        exempt = EXEMPT.search(previous)
        start = i + 1
        i += 1
        body = []
        while i < len(lines) and not lines[i].startswith("```"):
            body.append(lines[i])
            i += 1
        if i == len(lines):
            raise SystemExit(f"{path}:{start}: code block not closed")
        i += 1
        found.append((start, language, "\n".join(body) + "\n", exempt.group(1) if exempt else None))
    return found


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    with_python = "--no-python" not in sys.argv
    if len(args) != 3:
        raise SystemExit(__doc__)
    source, build, cli = Path(args[0]).resolve(), Path(args[1]).resolve(), Path(args[2]).resolve()
    documents = [source / "README.md"] + sorted((source / "docs").glob("*.md"))
    environment = dict(os.environ)
    environment["PATH"] = f"{cli.parent}{os.pathsep}{environment.get('PATH', '')}"
    environment["PYTHONPATH"] = str(build / "python")
    environment["MPLBACKEND"] = "Agg"
    if with_python:
        sys.path.insert(0, str(build / "python"))
        os.environ["MPLBACKEND"] = "Agg"
    ran = exempted = failed = 0
    for document in documents:
        name = document.relative_to(source)
        claims = [b for b in blocks(document) if b[1] in ("sh", "python")]
        if not claims:
            continue
        scratch = Path(tempfile.mkdtemp(prefix="liftdyn-snippets-"))
        (scratch / "data").symlink_to(source / "data")
        (scratch / "build").symlink_to(build)
        namespace = {"__name__": "__snippet__"}
        for line, language, text, reason in claims:
            if reason is not None:
                exempted += 1
                print(f"{name}:{line}: {language} block not run: {reason}")
                continue
            if language == "python" and not with_python:
                exempted += 1
                print(f"{name}:{line}: python block not run: the build has no Python module")
                continue
            ran += 1
            if language == "sh":
                result = subprocess.run(["bash", "-euo", "pipefail", "-c", text], cwd=scratch, env=environment,
                                        capture_output=True, text=True, timeout=600)
                ok = result.returncode == 0
                detail = f"exit {result.returncode}\n{result.stderr[-2000:]}"
            else:
                cwd = os.getcwd()
                os.chdir(scratch)
                try:
                    exec(compile(text, f"{name}:{line}", "exec"), namespace)
                    ok, detail = True, ""
                except Exception:  # noqa: BLE001 - every failure of a snippet is reported
                    ok, detail = False, traceback.format_exc(limit=3)
                finally:
                    os.chdir(cwd)
            status = "ok" if ok else "FAILED"
            print(f"{name}:{line}: {language} block {status}")
            if not ok:
                failed += 1
                print(text + detail, file=sys.stderr)
        shutil.rmtree(scratch, ignore_errors=True)
    print(f"{ran - failed} passed, {failed} failed, {exempted} skipped")
    if ran == 0:
        raise SystemExit("no snippet ran")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
