"""What the driver tests check of an output folder after a run ended, however it ended:
its checkpoints, waiting for the first one, and that every file in it can be read."""
import json
import os
import time
import xml.etree.ElementTree as ET

import h5py
import numpy as np

from expectations import expect


def checkpoints(folder):
    return sorted(f for f in os.listdir(folder) if f.startswith("checkpoint_") and f.endswith(".h5"))


def wait_for_checkpoint(process, folder):
    """Until the running process has written its first checkpoint; False if it ended first."""
    while not (os.path.isdir(folder) and checkpoints(folder)):
        if process.poll() is not None:
            return False
        time.sleep(0.02)
    return True


def every_file_opens(folder, label, unfinished_allowed=False):
    """Each file parses as its kind; the XDMF names only files that exist. A NAME.partial is
    a collective (MPI) write a kill interrupted, never renamed and removed at the next
    restart: allowed only where `unfinished_allowed`, and not read."""
    names = os.listdir(folder)
    partial = [n for n in names if n.endswith(".partial")]
    expect(unfinished_allowed or not partial, f"{label}: half-written .partial files {names}")
    for name in names:
        if name in partial:
            continue
        path = os.path.join(folder, name)
        kind = name[: -len(".staged")] if name.endswith(".staged") else name  # complete, not yet renamed
        try:
            if kind.endswith(".h5"):
                with h5py.File(path) as f:
                    f.visititems(lambda _, obj: obj[()] if isinstance(obj, h5py.Dataset) else None)
            elif kind.endswith(".json"):
                with open(path) as f:
                    json.load(f)
            elif kind.endswith(".xdmf"):
                for item in ET.parse(path).iter("DataItem"):
                    listed = item.text.split(":")[0]
                    expect(os.path.exists(os.path.join(folder, listed)), f"{label}: XDMF lists missing {listed}")
            elif kind.endswith(".csv"):
                np.loadtxt(path, delimiter=",", skiprows=1)
        except Exception as error:  # any failure to read is the finding
            expect(False, f"{label}: {name} does not open: {error}")
