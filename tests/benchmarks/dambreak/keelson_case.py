"""A Keelson case file for an interFoam case: every setting Keelson has an equivalent of is
read from the OpenFOAM case's own dictionaries (through `foamDictionary -expand`, so
#include and $macro are resolved by OpenFOAM itself), and the mesh is the case's
constant/polyMesh, read by Keelson's polyMesh reader. A setting Keelson cannot match is
refused by name, so "same settings" holds by construction and not by copying numbers."""

import os
import re
import subprocess

from foam_files import lookup, parse_dictionary, read_text


def expanded(case_dir, relative):
    path = os.path.join(case_dir, relative)
    try:
        text = subprocess.run(['foamDictionary', '-expand', path], check=True,
                              capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as error:
        raise RuntimeError('foamDictionary -expand %s failed (is OpenFOAM sourced?): %s'
                           % (path, error))
    return parse_dictionary(text, path)


def scalar(value, where):
    """A number, also from a dimensioned entry "[0 2 -1 0 0 0 0] 1e-06"."""
    if isinstance(value, list):
        value = value[-1]
    if not isinstance(value, (int, float)):
        raise ValueError('%s: %r is not a number' % (where, value))
    return float(value)


def switch(value, where):
    words = {'yes': True, 'on': True, 'true': True, 'no': False, 'off': False, 'false': False}
    if str(value) not in words:
        raise ValueError('%s: %r is not a switch' % (where, value))
    return words[str(value)]


def uniform(value, where):
    """The value of "uniform X" (scalar) or "uniform (x y z)"."""
    if not (isinstance(value, list) and len(value) == 2 and value[0] == 'uniform'):
        raise ValueError('%s: only uniform values are supported, not %r' % (where, value))
    v = value[1]
    return [float(x) for x in v] if isinstance(v, list) else float(v)


def scheme(entry, allowed, where):
    """The scheme name of "Gauss name [coefficients or grad(U)]" for Keelson."""
    words = entry if isinstance(entry, list) else [entry]
    name = words[1] if words[0] == 'Gauss' and len(words) > 1 else words[0]
    if name == 'limitedLinear' and (len(words) < 3 or scalar(words[2], where) != 1):
        raise ValueError('%s: Keelson\'s limitedLinear has coefficient 1, not %r' % (where, words))
    if name not in allowed:
        raise ValueError('%s: scheme %r has no Keelson equivalent (%s)' % (where, entry, allowed))
    return name


def _regex_entry(dictionary, name, where):
    for key, value in dictionary.items():
        if re.fullmatch(key, name):
            return value
    raise KeyError('%s: no entry matches %s' % (where, name))


_U_CONDITIONS = {'noSlip', 'fixedValue', 'slip', 'movingWallVelocity', 'inletOutlet',
                 'pressureInletOutletVelocity', 'empty', 'zeroGradient', 'symmetry'}
_P_CONDITIONS = {'fixedFluxPressure', 'totalPressure', 'fixedValue', 'zeroGradient', 'empty',
                 'symmetry'}
_ALPHA_CONDITIONS = {'fixedValue', 'inletOutlet', 'zeroGradient', 'empty', 'symmetry'}


def condition(spec, allowed, where):
    kind = spec['type']
    if kind not in allowed:
        raise ValueError('%s: condition %s has no Keelson equivalent' % (where, kind))
    out = {'type': kind}
    for key, name in (('value', 'value'), ('inletValue', 'inletValue'), ('p0', 'p0')):
        if key in spec:
            out[name] = uniform(spec[key], where + '/' + key)
    return out


def field_file(case_dir, name):
    """The initial field as the tutorial ships it: name.orig when there is one (setFields
    only changes the internal values, not the conditions)."""
    original = os.path.join('0', name + '.orig')
    return original if os.path.exists(os.path.join(case_dir, original)) else \
        os.path.join('0', name)


def boundary_patches(case_dir):
    text = read_text(os.path.join(case_dir, 'constant', 'polyMesh', 'boundary'))
    return re.findall(r'(\w+)\s*\{\s*type', text)


def keelson_case(case_dir, name, gauges, front, z):
    """The case as a dict (json.dump it). gauges: [(name, x, y0, y1)], front: (name, y, x0,
    x1), lines in the plane z, all [m], recorded by Keelson's own monitors as a
    cross-check of the measures taken from the written fields."""
    control = expanded(case_dir, 'system/controlDict')
    solution = expanded(case_dir, 'system/fvSolution')
    schemes = expanded(case_dir, 'system/fvSchemes')
    transport = expanded(case_dir, 'constant/transportProperties')
    gravity = expanded(case_dir, 'constant/g')
    set_fields = expanded(case_dir, 'system/setFieldsDict')
    fields = {'U': expanded(case_dir, field_file(case_dir, 'U')),
              'p_rgh': expanded(case_dir, field_file(case_dir, 'p_rgh')),
              'alpha': expanded(case_dir, field_file(case_dir, 'alpha.water'))}

    water, air = transport['phases']
    if water != 'water':
        raise ValueError('transportProperties: the first phase is %s; alpha.water expected'
                         % water)

    def phase(p):
        return {'density': scalar(transport[p]['rho'], p + '/rho'),
                'kinematicViscosity': scalar(transport[p]['nu'], p + '/nu')}

    defaults = set_fields.get('defaultFieldValues', [])
    background = 0.0
    for i in range(0, len(defaults) - 2, 3):
        if defaults[i] == 'volScalarFieldValue' and defaults[i + 1] == 'alpha.water':
            background = float(defaults[i + 2])
    regions = []
    items = set_fields.get('regions', [])
    for i in range(0, len(items), 2):
        if items[i] != 'boxToCell':
            raise ValueError('setFieldsDict: region %s; only boxToCell is supported' % items[i])
        box = items[i + 1]['box']
        values = items[i + 1]['fieldValues']
        value = next(float(values[k + 2]) for k in range(0, len(values), 3)
                     if values[k + 1] == 'alpha.water')
        regions.append({'box': {'min': [float(x) for x in box[0]],
                                'max': [float(x) for x in box[1]]}, 'value': value})

    bcs = {}
    for patch in boundary_patches(case_dir):
        bcs[patch] = {
            'U': condition(lookup(fields['U'], 'boundaryField/' + patch, 'U'),
                           _U_CONDITIONS, 'U/' + patch),
            'p_rgh': condition(lookup(fields['p_rgh'], 'boundaryField/' + patch, 'p_rgh'),
                               _P_CONDITIONS, 'p_rgh/' + patch),
            'alpha': condition(lookup(fields['alpha'], 'boundaryField/' + patch, 'alpha'),
                               _ALPHA_CONDITIONS, 'alpha.water/' + patch)}

    if control.get('writeControl') not in ('adjustable', 'adjustableRunTime', 'runTime'):
        raise ValueError('controlDict: writeControl %s; a write interval in seconds is '
                         'needed' % control.get('writeControl'))
    pimple = solution['PIMPLE']
    alpha_solver = _regex_entry(solution['solvers'], 'alpha.water', 'fvSolution/solvers')
    p_rgh = solution['solvers']['p_rgh']
    p_final = solution['solvers']['p_rghFinal']
    u_solver = solution['solvers']['U']
    if scheme(schemes['divSchemes']['div(phirb,alpha)'], ['linear'], 'div(phirb,alpha)') \
            != 'linear' or scheme(schemes['interpolationSchemes']['default'], ['linear'],
                                  'interpolationSchemes') != 'linear':
        raise ValueError('fvSchemes: Keelson interpolates linearly')
    laplacian = schemes['laplacianSchemes']['default']
    sn_grad = schemes['snGradSchemes']['default']
    if laplacian[-1] != sn_grad:
        raise ValueError('fvSchemes: laplacian %r and snGrad %r differ; Keelson has one '
                         'setting for both' % (laplacian, sn_grad))

    internal_u = uniform(fields['U']['internalField'], 'U/internalField')
    return {
        'keelson': 1,
        'name': name,
        'description': 'Generated by tests/benchmarks from the OpenFOAM case ' + case_dir +
                       ' on its own blockMesh polyMesh.',
        'mesh': {'type': 'openfoam',
                 'path': os.path.abspath(os.path.join(case_dir, 'constant', 'polyMesh'))},
        'fluids': {'water': phase(water), 'air': phase(air),
                   'surfaceTension': scalar(transport['sigma'], 'sigma'),
                   'gravity': [float(x) for x in gravity['value']]},
        'turbulence': {'model': 'laminar'},
        'initialConditions': {
            'U': internal_u,
            'p_rgh': uniform(fields['p_rgh']['internalField'], 'p_rgh/internalField'),
            'alpha': {'value': background, 'regions': regions}},
        'boundaryConditions': bcs,
        'solver': {
            'startTime': scalar(control['startTime'], 'startTime'),
            'endTime': scalar(control['endTime'], 'endTime'),
            'deltaT': scalar(control['deltaT'], 'deltaT'),
            'adjustTimeStep': switch(control['adjustTimeStep'], 'adjustTimeStep'),
            'maxCo': scalar(control['maxCo'], 'maxCo'),
            'maxAlphaCo': scalar(control['maxAlphaCo'], 'maxAlphaCo'),
            'maxDeltaT': scalar(control['maxDeltaT'], 'maxDeltaT'),
            'nOuterCorrectors': int(pimple['nOuterCorrectors']),
            'nCorrectors': int(pimple['nCorrectors']),
            'nNonOrthogonalCorrectors': int(pimple.get('nNonOrthogonalCorrectors', 0)),
            'momentumPredictor': switch(pimple['momentumPredictor'], 'momentumPredictor'),
            'alpha': {
                'nAlphaCorr': int(alpha_solver['nAlphaCorr']),
                'nAlphaSubCycles': int(alpha_solver['nAlphaSubCycles']),
                'cAlpha': scalar(alpha_solver['cAlpha'], 'cAlpha'),
                'nLimiterIter': int(alpha_solver['nLimiterIter']),
                'mulesCorrector': switch(alpha_solver.get('MULESCorr', 'no'), 'MULESCorr'),
                'tolerance': scalar(alpha_solver['tolerance'], 'alpha tolerance')},
            'schemes': {
                'ddt': scheme(schemes['ddtSchemes']['default'], ['Euler', 'backward'], 'ddt'),
                'gradient': scheme(schemes['gradSchemes']['default'],
                                   ['linear', 'leastSquares'], 'grad'),
                'divU': scheme(schemes['divSchemes']['div(rhoPhi,U)'],
                               ['upwind', 'linearUpwind', 'vanLeer', 'limitedLinear'],
                               'div(rhoPhi,U)'),
                'divAlpha': scheme(schemes['divSchemes']['div(phi,alpha)'],
                                   ['upwind', 'vanLeer', 'limitedLinear'], 'div(phi,alpha)'),
                'laplacian': scheme(sn_grad, ['corrected', 'uncorrected'], 'snGrad')},
            'pressure': {
                'tolerance': scalar(p_rgh['tolerance'], 'p_rgh/tolerance'),
                'relTol': scalar(p_rgh['relTol'], 'p_rgh/relTol'),
                'finalTolerance': scalar(p_final['tolerance'], 'p_rghFinal/tolerance'),
                'finalRelTol': scalar(p_final['relTol'], 'p_rghFinal/relTol'),
                'maxIterations': int(p_rgh.get('maxIter', 1000))},
            'velocity': {'tolerance': scalar(u_solver['tolerance'], 'U/tolerance'),
                         'relTol': scalar(u_solver['relTol'], 'U/relTol')},
            'threads': 1},
        'output': {'writeInterval': scalar(control['writeInterval'], 'writeInterval'),
                   'directory': 'results', 'fields': ['U', 'p', 'p_rgh', 'alpha']},
        'monitors': {
            'waterVolume': True,
            'gauges': [{'name': n, 'start': [x, y0, z], 'end': [x, y1, z], 'points': 200}
                       for n, x, y0, y1 in gauges],
            'fronts': [{'name': front[0], 'start': [front[2], front[1], z],
                        'end': [front[3], front[1], z], 'points': 200}]},
    }
