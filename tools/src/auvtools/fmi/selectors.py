"""The FMU's selectors by name: `scenario` and `controller` are Integers
whose descriptions list their values ("reference trajectory: 1 circle,
2 sinusoid, ..."; "who sets tau_u and tau_r: 1 backstepping, 2 open_loop,
3 compensated"), so a host can say `controller="compensated"` and pass the
Integer the FMU declares for it."""

import re

SELECTORS = ("scenario", "controller")

_PAIR = re.compile(r"\b(\d+)\s+([A-Za-z_]\w*)")


def parse_choices(description, lo=None, hi=None):
    """{name: value} of the "N name" pairs after the first colon of
    `description`, keeping the values within [lo, hi] where given."""
    text = (description or "").split(":", 1)[-1]
    lo = -(1 << 31) if lo is None else int(lo)
    hi = (1 << 31) - 1 if hi is None else int(hi)
    return {name: int(value) for value, name in _PAIR.findall(text) if lo <= int(value) <= hi}


def choices_of(variable):
    """{name: value} of an FMPy model variable: the items of its
    enumeration type if it has one, else the pairs of its description
    within its min and max."""
    declared = variable.declaredType
    if declared is not None and getattr(declared, "items", None):
        return {item.name: int(item.value) for item in declared.items}
    return parse_choices(variable.description, variable.min, variable.max)


class Selectors:
    """The values of the selectors by name: `{variable: {name: value}}`."""

    def __init__(self, table):
        self.table = table

    @classmethod
    def from_model_description(cls, md):
        """From an FMPy model description (`fmpy.read_model_description`)."""
        variables = {v.name: v for v in md.modelVariables}
        return cls({name: choices_of(variables[name]) for name in SELECTORS if name in variables})

    def value(self, variable, name):
        """The Integer of `variable` for the choice `name`; a ValueError
        naming the valid choices for an unknown one."""
        if variable not in self.table:
            raise ValueError(f"{variable!r} is not a selector; the selectors are {', '.join(self.table)}")
        valid = self.table[variable]
        if name not in valid:
            listed = ", ".join(f"{n} ({v})" for n, v in valid.items())
            raise ValueError(f"{variable} = {name!r} is not one of the model description's choices: {listed}")
        return valid[name]

    def name(self, variable, value):
        """The choice of `variable` whose Integer is `value`."""
        return next(n for n, v in self.table[variable].items() if v == value)

    def resolve(self, start):
        """`start` ({variable: value}) with each choice of a selector given
        by name replaced by its Integer; every other entry (a String
        variable's text among them) as it is."""
        return {k: self.value(k, v) if isinstance(v, str) and k in self.table else v for k, v in (start or {}).items()}
