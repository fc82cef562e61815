"""Reading what Keelson writes (io/results/ResultsLayout.h) with the Python standard
library only: the .pvd collection (times and files) and cell arrays of a .vtu in VTK's
XML format with appended raw data, optionally zlib-compressed, UInt32 or UInt64 block
headers (VTK file format, "XML File Formats", appended data and compressed blocks)."""

import array
import os
import struct
import sys
import xml.etree.ElementTree as ElementTree
import zlib

_TYPES = {'Float64': 'd', 'Float32': 'f', 'Int64': 'q', 'Int32': 'i', 'UInt64': 'Q',
          'UInt32': 'I', 'Int8': 'b', 'UInt8': 'B', 'Int16': 'h', 'UInt16': 'H'}


def read_collection(pvd_path):
    """[(time, absolute path of the .vtu)] of a ParaView collection, in time order."""
    root = ElementTree.parse(pvd_path).getroot()
    folder = os.path.dirname(os.path.abspath(pvd_path))
    entries = [(float(d.get('timestep')), os.path.join(folder, d.get('file')))
               for d in root.iter('DataSet')]
    return sorted(entries)


class VtuFile:
    def __init__(self, path):
        with open(path, 'rb') as f:
            data = f.read()
        marker = data.find(b'<AppendedData')
        if marker < 0:
            raise ValueError('%s: no appended data (Keelson writes appended raw)' % path)
        underscore = data.index(b'_', data.index(b'>', marker))
        self.path = path
        self.binary = data[underscore + 1:]
        self.root = ElementTree.fromstring(data[:data.index(b'>', marker) + 1] +
                                           b'</AppendedData></VTKFile>')
        encoding = self.root.find('AppendedData').get('encoding')
        if encoding != 'raw':
            raise ValueError('%s: appended data encoded %s, not raw' % (path, encoding))
        self.header = 'Q' if self.root.get('header_type') == 'UInt64' else 'I'
        self.compressed = self.root.get('compressor') is not None
        if self.compressed and self.root.get('compressor') != 'vtkZLibDataCompressor':
            raise ValueError('%s: compressor %s is not zlib' % (path, self.root.get('compressor')))
        self.order = '<' if self.root.get('byte_order', 'LittleEndian') == 'LittleEndian' \
            else '>'

    def _decode(self, element):
        offset = int(element.get('offset'))
        size = struct.calcsize(self.header)
        fmt = self.order + self.header
        if not self.compressed:
            (n_bytes,) = struct.unpack_from(fmt, self.binary, offset)
            raw = self.binary[offset + size:offset + size + n_bytes]
        else:
            n_blocks, _, _ = struct.unpack_from(self.order + 3 * self.header, self.binary, offset)
            sizes = struct.unpack_from(self.order + n_blocks * self.header, self.binary,
                                       offset + 3 * size)
            position = offset + (3 + n_blocks) * size
            blocks = []
            for s in sizes:
                blocks.append(zlib.decompress(self.binary[position:position + s]))
                position += s
            raw = b''.join(blocks)
        values = array.array(_TYPES[element.get('type')])
        values.frombytes(raw)
        if (self.order == '<') != (sys.byteorder == 'little'):
            values.byteswap()
        return values

    def _array(self, section, name):
        for element in self.root.iter(section):
            for a in element.iter('DataArray'):
                if a.get('Name') == name:
                    return self._decode(a)
        raise KeyError('%s: no %s array "%s"' % (self.path, section, name))

    def cell_array(self, name):
        return list(self._array('CellData', name))

    def time_value(self):
        return self._array('FieldData', 'TimeValue')[0]

    def cell_points(self):
        """Per cell the coordinates of its points, [(x, y, z), ...], any cell type."""
        points = self._array('Points', 'Points')
        connectivity = self._array('Cells', 'connectivity')
        offsets = self._array('Cells', 'offsets')
        cells, start = [], 0
        for end in offsets:
            cells.append([(points[3 * i], points[3 * i + 1], points[3 * i + 2])
                          for i in connectivity[start:end]])
            start = end
        return cells

    def cell_vectors(self, name):
        """A three-component cell array as [(x, y, z), ...]."""
        values = self._array('CellData', name)
        return [tuple(values[3 * i:3 * i + 3]) for i in range(len(values) // 3)]

    def cell_point_means(self):
        """Per cell the mean of its points: for a hexahedron (the only cell type checked
        here) its centre when it is a box."""
        points = self._array('Points', 'Points')
        connectivity = self._array('Cells', 'connectivity')
        offsets = self._array('Cells', 'offsets')
        types = self._array('Cells', 'types')
        means, start = [], 0
        for cell, end in enumerate(offsets):
            if types[cell] != 12:
                raise ValueError('%s: cell %d is VTK type %d, not a hexahedron'
                                 % (self.path, cell, types[cell]))
            ids = connectivity[start:end]
            means.append(tuple(sum(points[3 * i + k] for i in ids) / len(ids) for k in range(3)))
            start = end
        return means
