#!/usr/bin/python3
"""Small helpers for the OpenFOAM cases the studies make and read, and the one reader and writer
of the `key value;` dictionaries we generate and edit (drumProperties, drumDerived, a copy's
controlDict entries). The shell scripts read through it too:

    foam_case.py entry FILE KEY     prints KEY's value (quotes removed), nothing if FILE has no KEY
    foam_case.py unfinished CASE [--failed]
                                    sets aside the written times a write left unfinished (a full
                                    disk, a kill) and then, or after a failed stage (--failed),
                                    says whether the disk is full; exits 1 if a write was unfinished
"""
import os
import re
import sys


# The last line of every file OpenFOAM writes (IOobject::writeEndDivider), ascii or binary.
END_DIVIDER = b"// " + b"*" * 73 + b" //"


def written_times(case):
    """(time, name) of the case's directories named by a time, in time order."""
    out = []
    for name in os.listdir(case):
        try:
            out.append((float(name), name))
        except ValueError:
            continue
    return sorted(out)


def time_dirs(case, field="U"):
    """(time, name) of the case's time directories that hold `field`, in time order: the first
    (where the run started, often our own files) if it has the file at all, the solver's writes
    only where the file is whole (see unfinished_writes)."""
    times = written_times(case)
    return [(t, name) for k, (t, name) in enumerate(times)
            if (os.path.isfile if k == 0 else finished)(os.path.join(case, name, field))]


def finished(path):
    """Whether OpenFOAM finished writing the file: it ends with the end divider."""
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 2 * len(END_DIVIDER)))
            return f.read().rstrip().endswith(END_DIVIDER)
    except OSError:
        return False


def files_under(d):
    return sorted(os.path.relpath(os.path.join(r, f), d) for r, _, fs in os.walk(d) for f in fs)


def unfinished_writes(case):
    """[(name, why)] of the written times of `case` (a serial case or one processor directory)
    that a write left unfinished: a file not ending with OpenFOAM's end divider, or a file of the
    write before missing (the write stopped before it). The first time, where the run started
    (our own 0/ files, or a write checked before), is not the solver's write and is left alone."""
    out, before = [], None
    for t, name in written_times(case)[1:]:
        files = files_under(os.path.join(case, name))
        cut = [f for f in files if not finished(os.path.join(case, name, f))]
        missing = [f for f in before if f not in files] if before is not None else []
        if cut or missing:
            why = []
            if cut:
                why.append(", ".join(cut) + " cut short (no end line)")
            if missing:
                why.append(", ".join(missing) + " not written")
            out.append((name, "; ".join(why)))
        else:
            before = files
    return out


def set_aside_unfinished(case):
    """Renames each unfinished write of the case (its processor directories' too) to NAME.incomplete,
    so that no reader takes it for a result. [(directory, why)], and the last whole write's size."""
    parts = sorted(os.path.join(case, d) for d in os.listdir(case) if re.fullmatch(r"processor\d+", d)) or [case]
    found, write_bytes = [], 0
    for part in parts:
        bad = dict(unfinished_writes(part))
        for _, name in written_times(part)[1:]:
            d = os.path.join(part, name)
            if name in bad:
                os.replace(d, d + ".incomplete")
                found.append((d, bad[name]))
            else:
                write_bytes = max(write_bytes, sum(os.path.getsize(os.path.join(d, f)) for f in files_under(d)) * len(parts))
    return found, write_bytes


def free_bytes(path):
    st = os.statvfs(path)
    return st.f_bavail * st.f_frsize


def unfinished_command(case, failed=False):
    """Sets aside the unfinished writes; says whether the disk is full if any was or `failed` (a
    stage failed). 1 if any write was unfinished."""
    found, write_bytes = set_aside_unfinished(case)
    for d, why in found:
        print(f"{os.path.normpath(d)}: the write of t = {os.path.basename(d)} s was left unfinished ({why}): set aside as "
              f"{os.path.basename(d)}.incomplete; the earlier writes are whole", file=sys.stderr)
    free = free_bytes(case)
    if (found or failed) and free < max(1 << 20, write_bytes):
        print(f"{os.path.abspath(case)}: the disk is full: {free // 1024} kB free on its file system, a write of this "
              f"case takes {write_bytes // 1024} kB; free space, then run it again", file=sys.stderr)
    return 1 if found else 0


def entries(path):
    """The top-level-looking `key value;` entries of a dictionary (comments removed, quotes
    stripped; sub-dictionaries' braces are skipped, so use it on flat dictionaries)."""
    text = re.sub(r"//[^\n]*", "", open(path, encoding="utf-8").read())
    return {k: v.strip().strip('"') for k, v in re.findall(r"^\s*(\w+)\s+([^;{}]+);", text, flags=re.M)}


def entry(path, key, default=None):
    return entries(path).get(key, default)


def set_entry(path, key, value):
    """Set `key value;` in a dictionary we generate (drumProperties), appending it if absent."""
    text = open(path, encoding="utf-8").read()
    new, n = re.subn(rf"^(\s*{re.escape(key)}\s+)[^;]*;", rf"\g<1>{value};", text, flags=re.M)
    if n == 0:
        new = text.rstrip("\n") + f"\n{key} {value};\n"
    write_atomic(path, new)


def write_atomic(path, text):
    """Write a whole file, then rename it into place."""
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    if len(sys.argv) in (3, 4) and sys.argv[1] == "unfinished" and sys.argv[3:] in ([], ["--failed"]):
        sys.exit(unfinished_command(sys.argv[2], failed=sys.argv[3:] == ["--failed"]))
    if len(sys.argv) != 4 or sys.argv[1] != "entry":
        sys.exit(__doc__)
    value = entry(sys.argv[2], sys.argv[3])
    if value is not None:
        print(value)
