"""An SSP package's parameter bindings as one FMPy `parameter_set`.

FMPy (0.3.32) `simulate_ssp` applies no `ssd:ParameterBinding`: it ignores
them without a word, so an edited `.ssv` changes nothing. Pass it the set
this module builds from the package instead::

    from fmpy.ssp.simulation import simulate_ssp
    from suspension_ssp import parameter_set
    result = simulate_ssp(ssp, stop_time=9.0, step_size=1e-3,
                          parameter_set=parameter_set(ssp))

Every parameter of every component-level binding is checked against its
component's FMU: a name that is not a variable of it, or a binding this
module cannot read (system level, a prefix, a parameter mapping), raises
`ValueError` naming it. Nothing is skipped. Booleans become Python bools
(FMPy sets a boolean to `value != 0.0`, so the literal 'false' would be
true).
"""

import os
import shutil

from fmpy import extract, read_model_description
from fmpy.ssp.ssd import Component, Parameter, ParameterSet, read_ssd, read_ssv

__all__ = ["parameter_set"]


def _literal(parameter):
    if parameter.type == "Boolean":
        return parameter.value == "true"
    return parameter.value


def parameter_set(ssp, name="package"):
    """The parameters bound in the SSP package `ssp` (a `.ssp` file), each
    named `<component>.<variable>` as `simulate_ssp` expects."""
    ssd = read_ssd(ssp)
    if ssd.system.parameterBindings:
        raise ValueError(f"{ssp}: system-level parameter bindings are not supported, only a component's")
    unzipped = extract(ssp)
    parameters = []
    try:
        for component in ssd.system.elements:
            if not isinstance(component, Component):
                raise ValueError(f"{ssp}: element {component.name} is not an FMU component")
            fmu = os.path.join(unzipped, component.source)
            variables = {v.name: v for v in read_model_description(fmu, validate=False).modelVariables}
            for binding in component.parameterBindings:
                where = f"{ssp}: component {component.name}, {binding.source}"
                if binding.prefix:
                    raise ValueError(f"{where}: a binding prefix ('{binding.prefix}') is not supported")
                if binding.source is None:
                    raise ValueError(f"{where}: inline parameter values are not supported")
                for p in read_ssv(ssp, resource=binding.source).parameters:
                    variable = variables.get(p.name)
                    if variable is None:
                        raise ValueError(f"{where}: parameter {p.name} is not a variable of {component.source}")
                    if variable.causality not in ("parameter", "input"):
                        raise ValueError(
                            f"{where}: parameter {p.name} is a {variable.causality} of {component.source}, "
                            "which cannot be set")
                    parameters.append(Parameter(name=f"{component.name}.{p.name}", type=p.type,
                                                value=_literal(p)))
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    return ParameterSet(name=name, parameters=parameters)
