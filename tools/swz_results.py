# SPDX-License-Identifier: BSD-3-Clause
"""What the plotting tools check in a results folder before they read it, and how they record what they
write there (docs/summary_json.md, "One run per folder"): a folder holds one run, whose summary.json
lists its files ("files") and the fingerprint of its table ("table_fnv1a64"); swz boundary's
boundary_summary.json does the same for its tables ("tables_fnv1a64"). Fingerprints are 64-bit FNV-1a of
the file's bytes as 16 hex digits, as swz computes them (src/study/checksum.h).
"""
import contextlib
import fcntl
import json
import os


class ResultsProblem(Exception):
    """A results folder that does not hold one run: str() is 'PATH: problem'."""

    def __init__(self, path, message):
        super().__init__(f"{path}: {message}")


def fnv1a64_hex(data):
    h = 14695981039346656037
    for byte in data:
        h ^= byte
        h = (h * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


def file_fnv1a64(path):
    """The fingerprint of the file at PATH ("" for an empty path, as swz writes for no SRDF)."""
    if not path:
        return ""
    with open(path, "rb") as f:
        return fnv1a64_hex(f.read())


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            value = json.load(f)
    except FileNotFoundError:
        raise ResultsProblem(path, "no such file")
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise ResultsProblem(path, f"cannot read: {e}")
    if not isinstance(value, dict):
        raise ResultsProblem(path, "not a JSON object")
    return value


def check_table(folder, summary_name, table_name, fingerprint):
    """FOLDER/TABLE_NAME must have FINGERPRINT (from FOLDER/SUMMARY_NAME)."""
    summary_path = os.path.join(folder, summary_name)
    table_path = os.path.join(folder, table_name)
    if not isinstance(fingerprint, str):
        raise ResultsProblem(summary_path, f"no fingerprint of {table_name} (written by an older swz): run it again")
    try:
        actual = file_fnv1a64(table_path)
    except FileNotFoundError:
        raise ResultsProblem(table_path, f"missing: the run of {summary_path} did not write it there")
    except OSError as e:
        raise ResultsProblem(table_path, f"cannot read: {e}")
    if actual != fingerprint:
        raise ResultsProblem(table_path, f"not the table of {summary_path} (its content differs): the folder "
                             "mixes two runs; run again")


def check_run_table(folder, summary):
    """FOLDER/slices.csv is the table of SUMMARY (FOLDER/summary.json, a complete run)."""
    if summary.get("complete") is not True:
        raise ResultsProblem(os.path.join(folder, "summary.json"), "not a complete run (swz run --resume)")
    check_table(folder, "summary.json", "slices.csv", summary.get("table_fnv1a64"))


def check_boundary_tables(folder, boundary):
    """FOLDER/boundary.csv and boundary_slices.csv are those of BOUNDARY (FOLDER/boundary_summary.json)."""
    tables = boundary.get("tables_fnv1a64")
    for name in ("boundary.csv", "boundary_slices.csv"):
        check_table(folder, "boundary_summary.json", name, tables.get(name) if isinstance(tables, dict) else None)


def check_boundary_of_run(folder, run, boundary):
    """The boundary (FOLDER/boundary_summary.json) is of the run's robot, SRDF and branch."""
    robot = run.get("robot") if isinstance(run.get("robot"), dict) else {}
    for key, what in (("urdf_fnv1a64", "URDF"), ("meshes_fnv1a64", "collision meshes"), ("srdf_fnv1a64", "SRDF")):
        if boundary.get(key) != robot.get(key):
            raise ResultsProblem(os.path.join(folder, "boundary_summary.json"),
                                 f"its robot's {what} differ from the run's in summary.json: another run's boundary")
    if boundary.get("working_mode") != run.get("branch"):
        raise ResultsProblem(os.path.join(folder, "boundary_summary.json"),
                             f"its branch is '{boundary.get('working_mode')}', the run's (summary.json) "
                             f"'{run.get('branch')}': another run's boundary")


def check_robot_unchanged(folder, summary):
    """The robot files that SUMMARY names (read again by a tool) still have the run's content."""
    robot = summary.get("robot") if isinstance(summary.get("robot"), dict) else {}
    path = os.path.join(folder, "summary.json")
    for file_key, print_key, what in (("file", "urdf_fnv1a64", "URDF"), ("srdf_file", "srdf_fnv1a64", "SRDF")):
        file, stored = robot.get(file_key), robot.get(print_key)
        if not isinstance(stored, str):
            raise ResultsProblem(path, f"no robot.{print_key} (written by an older swz): run it again")
        try:
            actual = file_fnv1a64(file or "")
        except OSError as e:
            raise ResultsProblem(file, f"cannot read the run's {what}: {e.strerror or e}")
        if actual != stored:
            raise ResultsProblem(file, f"changed since the run in {folder} (its {what} fingerprint differs): "
                                 "run it again")


@contextlib.contextmanager
def folder_lock(folder):
    """The lock swz run and swz boundary hold on FOLDER while they write (src/study/output_lock.h: flock
    on the folder itself), taken without waiting."""
    fd = os.open(folder, os.O_RDONLY)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise ResultsProblem(folder, "a swz command is writing into it (see its .swz.lock): try again when it ends")
        yield
    finally:
        os.close(fd)  # releases the lock


def check_unchanged(folder, summary_name, checked):
    """FOLDER/SUMMARY_NAME, which must still be CHECKED (as a tool read it) but for "files" (None: any)."""
    summary_path = os.path.join(folder, summary_name)
    summary = read_json(summary_path)
    if checked is not None and {k: v for k, v in summary.items() if k != "files"} != {
            k: v for k, v in checked.items() if k != "files"}:
        raise ResultsProblem(summary_path, "replaced by another run while this tool drew: draw again")
    return summary


def register_files(folder, summary_name, paths, checked=None, take_lock=True):
    """Adds the PATHS that lie in FOLDER to FOLDER/SUMMARY_NAME's "files", so that the next run into the
    folder removes them with the rest of this run. Under the folder's lock; when CHECKED (the summary as
    the tool read it) is given, the summary must still be that one but for "files" (no run replaced it
    meanwhile). The summary is replaced atomically. TAKE_LOCK=False: the caller holds folder_lock."""
    summary_path = os.path.join(folder, summary_name)
    with folder_lock(folder) if take_lock else contextlib.nullcontext():
        summary = check_unchanged(folder, summary_name, checked)
        files = summary.get("files")
        if not isinstance(files, list):
            return  # a summary of an older swz: nothing lists the run's files
        here = os.path.realpath(folder)
        for path in paths:
            if os.path.dirname(os.path.realpath(path)) == here:
                name = os.path.basename(path)
                if name not in files:
                    files.append(name)
        temp = os.path.join(folder, f".{summary_name}.tmp{os.getpid()}")
        try:
            with open(temp, "w", encoding="utf-8") as f:
                f.write(json.dumps(summary, indent=2, sort_keys=True, ensure_ascii=False) + "\n")
            os.replace(temp, summary_path)
        finally:
            if os.path.exists(temp):
                os.remove(temp)
