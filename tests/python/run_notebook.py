# SPDX-License-Identifier: Apache-2.0
# Executes a notebook top to bottom with nbclient (Debian's python3-nbclient) in a fresh kernel,
# in WORK_DIR, which also gets the executed notebook and the plots it saves (HYDROSIM_FIGURES).
# Exit 0 if every cell ran; otherwise the failing cell's error and 1.
#   python3 run_notebook.py NOTEBOOK.ipynb WORK_DIR
import os
import pathlib
import sys

import nbclient
import nbformat


def main(notebook, work):
    work = pathlib.Path(work)
    work.mkdir(parents=True, exist_ok=True)
    os.environ["HYDROSIM_FIGURES"] = str(work)
    os.environ.setdefault("PYDEVD_DISABLE_FILE_VALIDATION", "1")  # ipykernel's debugger notice on every start
    nb = nbformat.read(notebook, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(work)}})
    try:
        client.execute()
    except nbclient.exceptions.CellExecutionError as e:
        print(e, file=sys.stderr)
        return 1
    finally:
        nbformat.write(nb, work / pathlib.Path(notebook).name)
    figures = sorted(p.name for p in work.glob("*.png") if p.stat().st_size > 1000)
    print("executed", len(nb.cells), "cells; figures:", ", ".join(figures))
    return 0 if figures == ["python_compare.png", "python_pi.png"] else 1


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
