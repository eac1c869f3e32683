"""Keyword arguments to the argument list the CLI would get.

Every option of ``shadelab render`` that is a row of the parameter table is a keyword argument
named like its flag (``--two-sided`` -> ``two_sided``). The value is written as the CLI's text
(the text form itself is passed as it is), and the C++ parser the CLI uses reads it: so every
option gives the CLI's bytes and the CLI's messages.
"""

from __future__ import annotations

import os

from . import _shadelab

# No typing, numbers or collections here: `import shadelab` in a batch job pays for every module
# it imports, and these are what it would cost most (the stubs carry the types).

_FIELDS = ("name", "flag", "key", "table", "type", "hint", "help", "default", "choices", "min",
           "max")


class Parameter(tuple):
    """One row of the parameter table (shadelab.parameters()): a read-only record.

    name: the keyword argument (or, for a light's key, the key); flag: the CLI flag, "" for
    none; key and table: the scene file's key and table ("" for the top level); type: number,
    whole_number, choice, on_off, colour, ..., light; hint: what the CLI's text looks like
    ("R,G,B"); help; default: as the CLI's text ("" for none); choices; min and max (or None).
    """

    __slots__ = ()
    _fields = _FIELDS

    def __new__(cls, **fields):  # noqa: D102
        return tuple.__new__(cls, tuple(fields[name] for name in _FIELDS))

    def __repr__(self) -> str:
        inner = ", ".join(f"{name}={value!r}" for name, value in zip(_FIELDS, self))
        return f"Parameter({inner})"

    def __getnewargs_ex__(self):  # noqa: D105  (pickle and copy)
        return (), self._asdict()

    def _asdict(self) -> dict:
        """The record as a dict, as a namedtuple's _asdict gives it."""
        return dict(zip(_FIELDS, self))


for _index, _field in enumerate(_FIELDS):
    setattr(Parameter, _field, property(lambda self, i=_index: tuple.__getitem__(self, i)))
del _index, _field


def _name_of(row: dict) -> str:
    flag = row["flag"]
    return flag[2:].replace("-", "_") if flag else row["key"]


PARAMETERS = tuple(
    Parameter(
        name=_name_of(row),
        flag=row["flag"],
        key=row["key"],
        table=row["table"],
        type=row["type"],
        hint=row["hint"],
        help=row["help"],
        default=row["default"],
        choices=tuple(row["choices"]),
        min=row["min"],
        max=row["max"],
    )
    for row in _shadelab._parameter_rows()
)

# The keyword arguments: the rows with a flag, by Python name.
OPTIONS = {p.name: p for p in PARAMETERS if p.flag}
# The [[light]] keys, for Light and light dicts.
LIGHT_KEYS = {p.key: p for p in PARAMETERS if p.table == "light"}
# The data images: True returns the array, a path writes the file as the CLI does.
DATA_IMAGES = ("depth", "normal", "object_id")


class Light:
    """A light, with the [[light]] keys of the scene file as keyword arguments.

    ``Light(position=(1, 2, 3), diffuse=(1, 0, 0))`` is ``--light "position=1,2,3 diffuse=1,0,0"``;
    the values are checked when it is rendered, with the CLI's rules and messages.
    """

    def __init__(self, **keys: Any) -> None:
        self.keys = dict(keys)

    def __repr__(self) -> str:
        inner = ", ".join(f"{k}={v!r}" for k, v in self.keys.items())
        return f"shadelab.Light({inner})"

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Light) and self.keys == other.keys

    def text(self) -> str:
        """The light as the CLI's --light text."""
        return _light_text(self.keys)


def _usage(message: str) -> _shadelab.UsageError:
    return _shadelab.UsageError(message)


def _number(name: str, value: Any, whole: bool = False) -> str:
    if isinstance(value, bool):
        raise _usage(f"{name}: expected a number, got {value!r}")
    if isinstance(value, int):
        return str(int(value))
    if not isinstance(value, float):
        import numbers  # only here: a NumPy scalar, say, rather than a plain int or float

        if isinstance(value, numbers.Integral):
            return str(int(value))
        if not isinstance(value, numbers.Real):
            raise _usage(f"{name}: expected a number, got {value!r}")
    number = float(value)
    # A whole number given as a float (ssaa=2.0, size=(640.0, 480)) is that number.
    if whole and number.is_integer():
        return str(int(number))
    return repr(number)


def no_nul(name: str, text: str) -> str:
    """text, unless it holds a NUL, which C++ would take as its end (cube\0.obj as cube)."""
    if "\0" in text:
        raise _usage(f"{name}: contains a NUL character, got {text!r}")
    return text


def _is_sequence(value: Any) -> bool:
    # A set or dict has no order, so {3, 1, 2} cannot say which number is x.
    if isinstance(value, (str, bytes, os.PathLike, set, frozenset, dict)):
        return False
    try:
        iter(value)
    except TypeError:
        return False
    return True


def _text(name: str, kind: str, value: Any) -> str:
    """The CLI's text for value of a row of type kind (name for messages)."""
    if isinstance(value, str):
        return value
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if kind == "on_off":
        if isinstance(value, (bool,)) or type(value).__name__ == "bool_":
            return "on" if value else "off"
        raise _usage(f"{name}: expected True or False (or on|off), got {value!r}")
    if isinstance(value, bool):
        raise _usage(f"{name}: expected a {kind.replace('_', ' ')}, got {value!r}")
    if kind == "size":
        if _is_sequence(value):
            items = list(value)
            if len(items) == 2:
                return f"{_number(name, items[0], True)}x{_number(name, items[1], True)}"
        raise _usage(f"{name}: expected (width, height) or 'WxH', got {value!r}")
    if kind == "terms":
        if _is_sequence(value) and all(isinstance(t, str) for t in value):
            return ",".join(value)
        raise _usage(f"{name}: expected a list of term names, got {value!r}")
    if _is_sequence(value):
        return ",".join(_number(name, item) for item in value)
    return _number(name, value, kind == "whole_number")


def _light_text(light: Any) -> str:
    if isinstance(light, str):
        return light
    if isinstance(light, Light):
        light = light.keys
    if not isinstance(light, dict):
        raise _usage(
            f"light: expected a str, dict or shadelab.Light (or a list of them), got {light!r}"
        )
    items = []
    for key, value in light.items():
        row = LIGHT_KEYS.get(key)
        # An unknown key goes to the CLI's parser as it is, for its message.
        text = _text(f"light {key}", row.type if row else "", value)
        items.append(f"{key}={text}")
    return " ".join(items)


def _lights(value: Any) -> List[str]:
    if isinstance(value, (str, dict, Light)):
        return [_light_text(value)]
    if _is_sequence(value):
        return [_light_text(item) for item in value]
    return [_light_text(value)]


def unknown_option(name: str) -> _shadelab.UsageError:
    candidates = list(OPTIONS)
    return _usage(f"unknown option '{name}'" + _shadelab._suggestion(name, candidates))


def to_args(options: Dict[str, Any]) -> Tuple[List[str], Dict[str, bool]]:
    """The CLI's flags for options, and which data images to return as arrays."""
    args: List[str] = []
    wanted = {name: False for name in DATA_IMAGES}
    for name, value in options.items():
        row = OPTIONS.get(name)
        if row is None:
            if name == "mesh":
                raise _usage("unknown option 'mesh' (the mesh is the first argument: "
                             "render(mesh, **options))")
            raise unknown_option(name)
        if value is None:
            continue  # the default, as if not given
        if name in DATA_IMAGES and not isinstance(value, (str, os.PathLike)):
            if isinstance(value, bool) or type(value).__name__ == "bool_":
                wanted[name] = bool(value)
                continue
            raise _usage(f"{name}: expected True, False or a file path, got {value!r}")
        if row.type == "light":
            for text in _lights(value):
                args.append(f"{row.flag}={no_nul(name, text)}")
            continue
        args.append(f"{row.flag}={no_nul(name, _text(name, row.type, value))}")
    return args, wanted


def mesh_args(mesh: Any) -> Tuple[List[str], Any]:
    """The CLI's arguments for a mesh given as a path (or a .toml scene), or the object that the
    renderer takes in memory (a Mesh or a Scene)."""
    if mesh is None:
        return [], None
    if isinstance(mesh, (str, os.PathLike)):
        path = os.fspath(mesh)
        if not isinstance(path, str):
            raise _usage(f"mesh: expected a str path, got {mesh!r}")
        no_nul("mesh", path)
        if path.lower().endswith(".toml"):
            return [f"--scene={path}"], None
        return ["--", path], None
    if isinstance(mesh, (_shadelab.Mesh, _shadelab.Scene)):
        return [], mesh
    raise _usage(
        "mesh: expected None, a path, a primitive spec, a shadelab.Mesh or a shadelab.Scene, "
        f"got {type(mesh).__name__}"
    )


def value_form(p: Parameter) -> str:
    """What an option accepts, for docstrings."""
    forms = {
        "number": "float",
        "whole_number": "int",
        "on_off": "bool",
        "colour": "(r, g, b) or grey",
        "colour_alpha": "(r, g, b[, a]) or grey",
        "path": "path",
        "vector": "(x, y, z)",
        "direction": "(x, y, z)",
        "attenuation": "(a, b, c)",
        "size": "(width, height)",
        "terms": "list of " + "|".join(("ambient", "diffuse", "specular", "emission")),
        "light": "str | dict | Light | list of them",
    }
    if p.type == "choice":
        form = "|".join(p.choices)
    else:
        form = forms.get(p.type, p.type)
    if p.name in DATA_IMAGES:
        form = "True (return the array) or " + form
    if not p.hint or p.type in ("choice", "path"):
        return form
    return f"{form}, or the text {p.hint}"
