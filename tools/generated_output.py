"""The last step of every generator in tools/: write its output, or (--check) fail if the committed one differs."""
import os
import sys


def write_or_check(path, text, check, generator):
    """Returns the exit status: 1 when checking and the committed file is stale."""
    if check:
        current = open(path).read() if os.path.exists(path) else ""
        if current != text:
            print(f"{path} is stale: rerun {generator}", file=sys.stderr)
            return 1
        print(f"{os.path.relpath(path)} is up to date")
        return 0
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    print(f"wrote {path}")
    return 0
