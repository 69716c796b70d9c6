"""The time series of fields a run wrote (core/xdmf_writer.cpp): fields.xdmf, the index, and
fields.h5, the data, read the way ParaView reads them (the .h5 relative to the .xdmf).

Only the P1 grid "mesh" is read: the unified solver's velocity, pressure, displacement and
the cell field "phase" live on it. Errors are raised as XdmfError with the file and what is
wrong, for the scripts to print.
"""
import os
import xml.etree.ElementTree as ET

import h5py
import numpy as np


class XdmfError(Exception):
    pass


class Step:
    """One output time: its datasets, read on demand."""

    def __init__(self, series, time, topology, geometry, attributes):
        self.series = series
        self.time = time
        self.topology_path = topology
        self.geometry_path = geometry
        self.attributes = attributes  # name -> (center, dataset path)

    def topology(self):
        return self.series.dataset(self.topology_path).astype(np.int64)

    def geometry(self):
        return self.series.dataset(self.geometry_path)

    def has(self, name):
        return name in self.attributes

    def field(self, name, center=None):
        if name not in self.attributes:
            raise XdmfError(f"{self.series.path}: no field '{name}' at t = {self.time:g} "
                            f"(fields there: {', '.join(sorted(self.attributes)) or 'none'})")
        where, path = self.attributes[name]
        if center and where != center:
            raise XdmfError(f"{self.series.path}: field '{name}' is a {where} field, expected a {center} field")
        return self.series.dataset(path)


class Series:
    """The steps of grid `grid` in an .xdmf file, in time order."""

    def __init__(self, path, grid="mesh"):
        self.path = path
        self.directory = os.path.dirname(os.path.abspath(path))
        self.files = {}
        try:
            root = ET.parse(path).getroot()
        except FileNotFoundError:
            raise XdmfError(f"{path} does not exist (run with --set output.fields=true to write fields)")
        except (OSError, ET.ParseError) as error:
            raise XdmfError(f"{path}: {error}")
        collection = None
        for top in root.iter("Grid"):
            if top.get("Name") == grid and top.get("GridType") == "Collection":
                collection = top
                break
        if collection is None:
            raise XdmfError(f"{path}: no time series grid '{grid}'")
        self.topology_type = None
        self.steps = [self._step(g) for g in collection.findall("Grid")]
        if not self.steps:
            raise XdmfError(f"{path}: grid '{grid}' has no steps")

    def _step(self, element):
        topology, geometry, time = element.find("Topology"), element.find("Geometry"), element.find("Time")
        if topology is None or geometry is None or time is None:
            raise XdmfError(f"{self.path}: a step lacks its Time, Topology or Geometry")
        self.topology_type = topology.get("TopologyType")
        attributes = {a.get("Name"): (a.get("Center"), self._item(a)) for a in element.findall("Attribute")}
        return Step(self, float(time.get("Value")), self._item(topology), self._item(geometry), attributes)

    def _item(self, element):
        item = element.find("DataItem")
        if item is None or item.get("Format") != "HDF":
            raise XdmfError(f"{self.path}: {element.tag} has no HDF DataItem")
        return item.text.strip()

    def dataset(self, reference):
        file_name, _, dataset = reference.partition(":")
        path = os.path.join(self.directory, file_name)
        if path not in self.files:
            if not os.path.exists(path):
                raise XdmfError(f"{path} (referenced by {self.path}) does not exist")
            self.files[path] = h5py.File(path, "r")
        if dataset not in self.files[path]:
            raise XdmfError(f"{path} has no dataset {dataset}")
        return self.files[path][dataset][()]

    def times(self):
        return [s.time for s in self.steps]

    def nearest(self, time):
        """The step whose time is nearest `time`; an error if `time` lies outside the series
        by more than half the last output interval."""
        times = np.array(self.times())
        margin = 0.5 * (times[-1] - times[-2]) if len(times) > 1 else 0.0
        if time < times[0] - margin or time > times[-1] + margin:
            raise XdmfError(f"{self.path}: no output near t = {time:g} (outputs from {times[0]:g} to {times[-1]:g})")
        return self.steps[int(np.argmin(np.abs(times - time)))]

    def moved_coordinates(self, step, dim=2):
        """The mesh at `step`, its first `dim` coordinates (the plane's two by default). The
        writer stores the moved (ALE) mesh as the geometry; where a step refers to the first
        step's geometry while its displacement is not zero (the reference mesh kept), the
        displacement is added to it."""
        x = step.geometry()
        if step.has("displacement") and step.geometry_path == self.steps[0].geometry_path:
            d = step.field("displacement", "Node")
            if np.any(d != 0.0):
                x = x + d
        return x[:, :dim]
