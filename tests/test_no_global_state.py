"""No process-global mutable state in the app or the library: no ``global`` statement, no
module list or dict that the module changes. What a window shares lives on its application context
(``app.qt.context.AppContext``), so that two windows, or one test and the next, never
see each other's."""

import ast
from pathlib import Path

APP = Path(__file__).resolve().parent.parent / "app"
LIBRARY = APP.parent / "freerot"

#: The calls that make a container a module could change.
CONTAINERS = {"list", "dict", "set", "defaultdict", "OrderedDict", "deque", "Counter"}
CONTAINERS |= {"WeakSet", "WeakValueDictionary", "WeakKeyDictionary"}
#: The methods that change a container in place.
CHANGES = {"append", "extend", "insert", "add", "update", "clear", "pop", "popitem", "remove"}
CHANGES |= {"discard", "setdefault", "appendleft", "extendleft", "sort", "reverse"}

#: (module, name) of a module-level container that is changed, each with why it must be:
#: none today, and a new one needs a reason written here.
ALLOWED: dict[tuple[str, str], str] = {}


def _modules():
    for path in sorted([*APP.rglob("*.py"), *LIBRARY.rglob("*.py")]):
        yield path.relative_to(APP.parent).with_suffix("").as_posix().replace("/", "."), path


def _makes_container(value: ast.expr | None) -> bool:
    if isinstance(value, (ast.List, ast.Dict, ast.Set, ast.ListComp, ast.DictComp, ast.SetComp)):
        return True
    if isinstance(value, ast.Call):
        called = value.func
        name = called.attr if isinstance(called, ast.Attribute) else getattr(called, "id", "")
        return name in CONTAINERS
    return False


def _bound_containers(body: list[ast.stmt]) -> set[str]:
    names = set()
    for statement in body:
        if isinstance(statement, ast.Assign) and _makes_container(statement.value):
            names |= {target.id for target in statement.targets if isinstance(target, ast.Name)}
        elif (
            isinstance(statement, ast.AnnAssign)
            and isinstance(statement.target, ast.Name)
            and _makes_container(statement.value)
        ):
            names.add(statement.target.id)
    return names


def module_containers(tree: ast.Module) -> set[str]:
    """The names the module's own top level binds to a new list, dict, set or the like."""
    return _bound_containers(tree.body)


def class_containers(tree: ast.Module) -> set[tuple[str, str]]:
    """(class, attribute) for each container a class body binds: one for all its objects."""
    return {
        (node.name, name)
        for node in ast.walk(tree)
        if isinstance(node, ast.ClassDef)
        for name in _bound_containers(node.body)
    }


def changed_attributes(tree: ast.Module) -> set[tuple[str, str]]:
    """(owner, attribute) changed in place anywhere: ``Owner.x.append()``, ``cls.x[k] = v``."""
    found = set()
    for node in ast.walk(tree):
        changed: ast.expr | None = None
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr in CHANGES
        ):
            changed = node.func.value
        elif isinstance(node, ast.Subscript) and isinstance(node.ctx, (ast.Store, ast.Del)):
            changed = node.value
        if isinstance(changed, ast.Attribute) and isinstance(changed.value, ast.Name):
            found.add((changed.value.id, changed.attr))
    return found


def changed_names(tree: ast.Module) -> set[str]:
    """The plain names that the module changes in place anywhere: ``x.append()``, ``x[k] = v``."""
    names = set()
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr in CHANGES
            and isinstance(node.func.value, ast.Name)
        ):
            names.add(node.func.value.id)
        targets: list[ast.expr] = []
        if isinstance(node, (ast.Assign, ast.Delete)):
            targets = list(node.targets)
        elif isinstance(node, (ast.AugAssign, ast.AnnAssign)):
            targets = [node.target]
        for target in targets:
            if isinstance(target, ast.Subscript) and isinstance(target.value, ast.Name):
                names.add(target.value.id)
            if isinstance(node, ast.AugAssign) and isinstance(target, ast.Name):
                names.add(target.id)
    return names


def global_statements(tree: ast.Module) -> list[tuple[int, list[str]]]:
    return [(node.lineno, node.names) for node in ast.walk(tree) if isinstance(node, ast.Global)]


def test_no_module_in_app_has_a_global_statement():
    found = {
        f"{module}:{line} global {', '.join(names)}"
        for module, path in _modules()
        for line, names in global_statements(ast.parse(path.read_text(encoding="utf-8")))
    }
    assert sorted(found) == []


def shared_containers(tree: ast.Module) -> set[str]:
    """The module's containers, and its classes', that its code changes."""
    shared = module_containers(tree) & changed_names(tree)
    changed = changed_attributes(tree)
    shared |= {
        f"{owner}.{name}"
        for owner, name in class_containers(tree)
        if (owner, name) in changed or ("cls", name) in changed
    }
    return shared


def test_no_module_in_app_changes_a_container_of_its_own():
    found = set()
    for module, path in _modules():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for name in shared_containers(tree):
            if (module, name) not in ALLOWED:
                found.add(f"{module}.{name}")
    assert sorted(found) == []


def test_every_allowed_container_says_why_and_still_exists():
    for (module, name), why in ALLOWED.items():
        assert why.strip(), f"{module}.{name}: say why it must be module state"
        path = APP.parent / (module.replace(".", "/") + ".py")
        tree = ast.parse(path.read_text(encoding="utf-8"))
        assert name in shared_containers(tree), f"{module}.{name} is gone"


def test_the_checks_find_what_they_look_for():
    # The checks themselves: a module with each kind of state is caught.
    tree = ast.parse(
        "_seen = []\n_by_name: dict[str, int] = {}\n_kept = weakref.WeakSet()\n_count = 0\n"
        "def note(x):\n    global _count\n    _count += 1\n    _seen.append(x)\n"
        "    _by_name[x] = 1\n    _kept.add(x)\n"
    )
    assert shared_containers(tree) == {"_seen", "_by_name", "_kept"}
    assert global_statements(tree) == [(6, ["_count"])]
    constants = ast.parse("NAMES = ['a', 'b']\nTABLE = {'a': 1}\ndef f():\n    return NAMES[0]\n")
    assert shared_containers(constants) == set()
    classes = ast.parse(
        "class Gallery:\n    _pictures: dict = {}\n    NAMES = ('a',)\n"
        "    def draw(self, name):\n        Gallery._pictures[name] = 1\n"
        "class Log:\n    lines = []\n    @classmethod\n    def note(cls, x):\n"
        "        cls.lines.append(x)\n"
    )
    assert shared_containers(classes) == {"Gallery._pictures", "Log.lines"}
