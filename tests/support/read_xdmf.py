#!/usr/bin/python3
"""Read an XDMF time series the way a viewer would, and print it as JSON.

Usage: read_xdmf.py FILE.xdmf [--shapes-only]

Parses the XDMF with xml.etree (so a malformed index fails here), follows every HDF DataItem
to its dataset with h5py (relative to the .xdmf, as ParaView does), checks that the declared
Dimensions match the dataset, and prints

  {"grids": {NAME: [{"time": t,
                     "topology": {"type", "elements", "shape", "values"},
                     "geometry": {"type", "shape", "values"},
                     "attributes": {NAME: {"type", "center", "shape", "values"}}}, ...]}}

Exits non-zero with a message on stderr when the file cannot be read or is inconsistent.
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

import h5py


def fail(message):
    sys.stderr.write(f"read_xdmf.py: {message}\n")
    sys.exit(1)


class Reader:
    def __init__(self, path, with_values):
        self.directory = os.path.dirname(os.path.abspath(path))
        self.with_values = with_values
        self.files = {}

    def data(self, item):
        """Declared shape, actual shape and values of one DataItem."""
        if item is None:
            fail("an element has no DataItem")
        if item.get("Format", "XML") != "HDF":
            fail(f"DataItem format {item.get('Format')} is not HDF")
        declared = [int(d) for d in item.get("Dimensions", "").split()]
        file_name, _, dataset_path = item.text.strip().partition(":")
        path = os.path.join(self.directory, file_name)
        if path not in self.files:
            if not os.path.exists(path):
                fail(f"{path} (referenced by the XDMF) does not exist")
            self.files[path] = h5py.File(path, "r")
        h5 = self.files[path]
        if dataset_path not in h5:
            fail(f"{path} has no dataset {dataset_path}")
        dataset = h5[dataset_path]
        if list(dataset.shape) != declared:
            fail(f"{path}:{dataset_path} has shape {list(dataset.shape)}, the XDMF says {declared}")
        entry = {"dataset": dataset_path, "shape": list(dataset.shape)}
        if self.with_values:
            entry["values"] = dataset[()].tolist()
        return entry

    def grid(self, element):
        time = element.find("Time")
        topology = element.find("Topology")
        geometry = element.find("Geometry")
        if topology is None or geometry is None:
            fail(f"grid {element.get('Name')} lacks a Topology or Geometry")
        step = {
            "time": float(time.get("Value")) if time is not None else None,
            "topology": dict(type=topology.get("TopologyType"),
                             elements=int(topology.get("NumberOfElements", -1)),
                             **self.data(topology.find("DataItem"))),
            "geometry": dict(type=geometry.get("GeometryType"), **self.data(geometry.find("DataItem"))),
            "attributes": {},
        }
        for attribute in element.findall("Attribute"):
            step["attributes"][attribute.get("Name")] = dict(
                type=attribute.get("AttributeType"), center=attribute.get("Center"),
                **self.data(attribute.find("DataItem")))
        return step


def main():
    args = sys.argv[1:]
    if not args or args[0].startswith("-"):
        fail("usage: read_xdmf.py FILE.xdmf [--shapes-only]")
    path = args[0]
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as error:
        fail(f"{path}: {error}")
    if root.tag != "Xdmf":
        fail(f"{path}: root element is {root.tag}, not Xdmf")
    domain = root.find("Domain")
    if domain is None:
        fail(f"{path}: no Domain")

    reader = Reader(path, with_values="--shapes-only" not in args)
    grids = {}
    for top in domain.findall("Grid"):
        name = top.get("Name")
        if top.get("GridType") == "Collection":
            grids[name] = [reader.grid(g) for g in top.findall("Grid")]
        else:
            grids[name] = [reader.grid(top)]
    json.dump({"version": root.get("Version"), "grids": grids}, sys.stdout)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
