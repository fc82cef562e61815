"""Reading OpenFOAM ASCII files without OpenFOAM: dictionaries (as printed by
`foamDictionary -expand`, so no #include or $macro is left), polyMesh lists and cell
fields. Only what the damBreak comparison needs; anything else is refused by name."""

import gzip
import os
import re

_COMMENTS = re.compile(r'//[^\n]*|/\*.*?\*/', re.S)


def read_text(path):
    """The text of an OpenFOAM file, gunzipping `path`.gz when only that exists."""
    if not os.path.exists(path) and os.path.exists(path + '.gz'):
        with gzip.open(path + '.gz', 'rt') as f:
            return f.read()
    with open(path) as f:
        return f.read()


def _tokens(text):
    """Punctuation, "strings" and words; a word keeps the balanced parentheses it opens
    (keywords such as div(rhoPhi,U), values such as grad(U))."""
    text = _COMMENTS.sub(' ', text)
    tokens, i, n = [], 0, len(text)
    while i < n:
        ch = text[i]
        if ch.isspace():
            i += 1
        elif ch in '(){};':
            tokens.append(ch)
            i += 1
        elif ch == '"':
            end = text.index('"', i + 1)
            tokens.append(text[i:end + 1])
            i = end + 1
        else:
            start, depth = i, 0
            while i < n and not text[i].isspace() and text[i] not in '{};"':
                if text[i] == '(':
                    depth += 1
                elif text[i] == ')':
                    if depth == 0:
                        break
                    depth -= 1
                i += 1
            tokens.append(text[start:i])
    return tokens


class _Parser:
    def __init__(self, tokens, where):
        self.tokens = tokens
        self.pos = 0
        self.where = where

    def fail(self, why):
        raise ValueError('%s: token %d: %s' % (self.where, self.pos, why))

    def peek(self):
        return self.tokens[self.pos] if self.pos < len(self.tokens) else None

    def take(self):
        token = self.peek()
        if token is None:
            self.fail('unexpected end of file')
        self.pos += 1
        return token

    def dictionary(self, closing):
        entries = {}
        while self.peek() != closing:
            if closing is not None and self.peek() is None:
                self.fail('missing "}"')
            key = self.take().strip('"')
            if key.startswith('#'):
                self.fail('directive %s: pass the file through foamDictionary -expand' % key)
            if self.peek() == '{':
                self.take()
                entries[key] = self.dictionary('}')
                self.take()
            else:
                value = []
                while self.peek() != ';':
                    value.append(self.value())
                self.take()
                entries[key] = value[0] if len(value) == 1 else value
        return entries

    def value(self):
        token = self.take()
        if token == '(':
            items = []
            while self.peek() != ')':
                items.append(self.value())
            self.take()
            return items
        if token == '{':
            entries = self.dictionary('}')
            self.take()
            return entries
        if token in (')', '}', ';'):
            self.fail('unexpected "%s"' % token)
        return _number_or_word(token)


def _number_or_word(token):
    try:
        return int(token)
    except ValueError:
        pass
    try:
        return float(token)
    except ValueError:
        return token.strip('"')


def parse_dictionary(text, where='dictionary'):
    """A dict of entries; sub-dictionaries are dicts, lists are lists, numbers are numbers."""
    return _Parser(_tokens(text), where).dictionary(None)


def lookup(dictionary, path, where):
    """dictionary['a']['b'] for path 'a/b', with an error naming the missing entry."""
    node = dictionary
    for key in path.split('/'):
        if not isinstance(node, dict) or key not in node:
            raise KeyError('%s: no entry %s' % (where, path))
        node = node[key]
    return node


def _body_after_header(text, path):
    header = re.search(r'FoamFile\s*\{(.*?)\}', text, re.S)
    if header is None:
        raise ValueError('%s: no FoamFile header' % path)
    if re.search(r'format\s+binary', header.group(1)):
        raise ValueError('%s: binary format; write the case with writeFormat ascii' % path)
    return text[header.end():]


def read_list(path):
    """The one top-level list of a polyMesh file, as a list of token groups: numbers for
    labelList, tuples for vectorField and faceList."""
    body = _COMMENTS.sub(' ', _body_after_header(read_text(path), path))
    start = re.search(r'(\d+)\s*\(', body)
    if start is None:
        raise ValueError('%s: no list found' % path)
    count = int(start.group(1))
    inner = body[start.end():body.rindex(')')]
    if '(' in inner:
        # faces "4(a b c d)" or points "(x y z)": one group per parenthesis pair
        groups = re.findall(r'\(([^()]*)\)', inner)
        items = [tuple(_number_or_word(t) for t in g.split()) for g in groups]
    else:
        items = [_number_or_word(t) for t in inner.split()]
    if len(items) != count:
        raise ValueError('%s: the list says %d entries but holds %d' % (path, count, len(items)))
    return items


def read_internal_scalar_field(path, n_cells):
    """The internalField of a volScalarField as a list of n_cells floats."""
    body = _COMMENTS.sub(' ', _body_after_header(read_text(path), path))
    uniform = re.search(r'internalField\s+uniform\s+([^;\s]+)\s*;', body)
    if uniform:
        return [float(uniform.group(1))] * n_cells
    field = re.search(r'internalField\s+nonuniform\s+List<scalar>\s+(\d+)\s*\(([^)]*)\)',
                      body)
    if field is None:
        raise ValueError('%s: no scalar internalField' % path)
    values = [float(t) for t in field.group(2).split()]
    if int(field.group(1)) != len(values) or len(values) != n_cells:
        raise ValueError('%s: internalField has %d values, the mesh %d cells'
                         % (path, len(values), n_cells))
    return values
