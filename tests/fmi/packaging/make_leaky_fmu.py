#!/usr/bin/env python3
"""Makes a deliberately non-self-contained FMU (a copy of libxml2 posing as the binary) so the
archive checker is shown to catch dependencies that resolve outside the FMU."""
import ctypes.util
import os
import sys
import zipfile

out = sys.argv[1]
lib = "/usr/lib/x86_64-linux-gnu/libxml2.so.2"
md = ('<?xml version="1.0"?><fmiModelDescription fmiVersion="2.0" modelName="leaky" guid="{0}">'
      '<CoSimulation modelIdentifier="leaky"/><ModelVariables/><ModelStructure/></fmiModelDescription>')
with zipfile.ZipFile(out, "w") as z:
    z.writestr("modelDescription.xml", md)
    z.write(os.path.realpath(lib), "binaries/linux64/leaky.so")
    z.writestr("documentation/index.html", "<html></html>")
    z.writestr("resources/", "")
