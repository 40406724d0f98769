#!/usr/bin/env python3
"""Checks that every Makefile target can run on a fresh Debian machine after install-deps.

For each target of ROOT/Makefile (its recipe and its prerequisites' recipes, with the Makefile's
variables expanded), and for .ci/run, it follows the scripts they run (every project .sh and .py
file named on a command line, recursively) and collects the external programs they call: the
command words of bash, `-DCMAKE_<LANG>_COMPILER[_LAUNCHER]=X` flags (CMake runs X), and in
Python the modules imported and the programs run by subprocess. Each program must be
- in PROGRAMS below (program -> Debian package), else the check fails and names the script
  and line that calls it, so that the table learns it; and
- provided by a package that every Debian system has (BASE) or that scripts/install-deps.sh
  installs, or guarded in the script that calls it (`command -v X` / `shutil.which("X")` before
  the call: the script works without it).
Prints each problem as `target: file:line: ...` and exits 1 if any.

The bash reader is a scanner, not a parser: quotes, $(...), <(...), ${...}, $((...)),
redirections, heredocs (skipped) and comments; a script that uses `case` or backticks, which it
does not read, is reported rather than passed.
Usage: check_make_tools.py [--list] [ROOT]   (--list: every call found, per target)
"""
import ast
import pathlib
import re
import sys

# Programs and Python modules the scripts call, and the Debian package of each.
PROGRAMS = {
    # building, testing, packaging
    "make": "build-essential", "cmake": "cmake", "ctest": "cmake", "pkg-config": "pkg-config",
    "clang++": "clang", "clang": "clang", "ccache": "ccache", "git": "git",
    "apt-get": "apt", "dpkg-query": "dpkg",
    # interpreters and tools of the scripts
    "bash": "bash", "sh": "dash", "python3": "python3", "gnuplot": "gnuplot-nox", "parallel": "parallel",
    "sbatch": "slurm-wlm", "squeue": "slurm-wlm", "munged": "munge",
    "sshd": "openssh-server", "ssh": "openssh-client", "ssh-keygen": "openssh-client",
    "xvfb-run": "xvfb", "identify": "imagemagick", "convert": "imagemagick", "sumo": "sumo",
    "netconvert": "sumo", "perl": "perl-base", "unshare": "util-linux", "lscpu": "util-linux",
    "awk": "mawk", "sed": "sed", "grep": "grep", "tar": "tar", "xargs": "findutils", "find": "findutils",
    "nohup": "coreutils",
    "diff": "diffutils", "cmp": "diffutils", "gzip": "gzip", "hostname": "hostname",
}
for _tool in ("basename cat chmod comm cp cut date dirname du env head id install ln ls mkdir mktemp mv "
              "nice nproc paste printf readlink realpath rm rmdir seq sleep sort stat tail tee timeout touch "
              "tr true false uname uniq wc whoami yes").split():
    PROGRAMS[_tool] = "coreutils"
MODULES = {"numpy": "python3-numpy", "pandas": "python3-pandas", "matplotlib": "python3-matplotlib",
           "sumolib": "sumo-tools", "pytest": "python3-pytest"}
# On every Debian system: the Essential packages and the `required` ones a minimal install has.
BASE = {"bash", "dash", "coreutils", "dpkg", "findutils", "grep", "sed", "tar", "gzip", "diffutils",
        "util-linux", "hostname", "perl-base", "mawk", "apt"}
# Project modules a script imports: the Python module `import overtake` is built by the project.
PROJECT_MODULES = {"overtake"}

BUILTINS = set("""! : . [ [[ ]] { } alias bg break builtin cd command continue declare echo eval exec exit
export false fg getopts hash jobs kill let local mapfile printf pwd read readarray readonly return set shift
source test then do done else elif fi if while until for in time trap true type ulimit umask unalias unset
wait""".split())
KEYWORDS = {"if", "then", "else", "elif", "do", "while", "until", "!", "{", "time"}  # a command follows
PREFIXES = {"exec", "nice", "time", "env", "xargs", "nohup", "timeout", "sudo", "!"}  # run the next word
OPERATORS = ";|&()\n"


class Unsupported(Exception):
    pass


def scan_bash(text):
    """[(line, [words])] of the simple commands in a bash text, those inside $(...) too. A word is
    its text with quotes removed; a word that begins with an expansion starts with '$'."""
    commands, heredocs = [], []
    n = len(text)
    line = 1

    def skip_heredocs(i):
        """At the start of a line: past the bodies of the heredocs opened on the line before."""
        nonlocal line
        while heredocs:
            delimiter, strip = heredocs.pop(0)
            while i < n:
                end = text.find("\n", i)
                end = n if end < 0 else end
                body = text[i:end]
                i = end + 1
                line += 1
                if (body.lstrip("\t") if strip else body) == delimiter:
                    break
        return i

    def scan(i, closer, sink=commands):
        """Scans commands from i up to the matching closer (None: the end); returns the index after it."""
        nonlocal line
        words, word, started = [], [], False
        redirect = False
        cmd_line = line

        def end_word():
            nonlocal word, started, redirect
            if started:
                text_word = "".join(word)
                if redirect:
                    redirect = False
                else:
                    words.append(text_word)
            word, started = [], False

        def end_command():
            nonlocal words, cmd_line, redirect
            end_word()
            redirect = False
            if words:
                sink.append((cmd_line, words))
            words = []
            cmd_line = line

        while i < n:
            c = text[i]
            if closer and c == closer:
                end_command()
                return i + 1
            if c == "\\" and i + 1 < n:
                if text[i + 1] == "\n":
                    line += 1
                else:
                    word.append(text[i + 1])
                    started = True
                i += 2
                continue
            if c == "'":
                j = text.find("'", i + 1)
                j = n if j < 0 else j
                line += text.count("\n", i, j)
                word.append(text[i + 1:j])
                started = True
                i = j + 1
                continue
            if c == '"':
                i += 1
                started = True
                while i < n and text[i] != '"':
                    if text[i] == "\\":
                        word.append(text[i + 1:i + 2])
                        i += 2
                    elif text[i] == "$":
                        i = dollar(i, word)
                    else:
                        if text[i] == "\n":
                            line += 1
                        word.append(text[i])
                        i += 1
                i += 1
                continue
            if c == "`":
                raise Unsupported(f"line {line}: backticks (use $(...))")
            if c == "$":
                i = dollar(i, word)
                started = True
                continue
            if c == "#" and not started:
                j = text.find("\n", i)
                i = n if j < 0 else j
                continue
            if c in "<>":
                if text.startswith("<<<", i):
                    end_word()
                    redirect = True
                    i += 3
                    continue
                if text.startswith("<<", i):
                    m = re.match(r"<<(-?)\s*(['\"]?)([A-Za-z_][A-Za-z0-9_]*)\2", text[i:])
                    if m:
                        end_word()
                        heredocs.append((m.group(3), m.group(1) == "-"))
                        i += m.end()
                        continue
                if i + 1 < n and text[i + 1] == "(":  # process substitution
                    end_word()
                    i = scan(i + 2, ")")
                    continue
                if started and all(ch.isdigit() for ch in word):
                    word, started = [], False  # the fd of 2> ...
                end_word()
                i += 1
                duplicate = False  # >&1: the target is the fd, no word follows
                while i < n and text[i] in ">&":
                    duplicate = duplicate or text[i] == "&"
                    i += 1
                while i < n and text[i].isdigit():
                    i += 1
                redirect = not duplicate
                continue
            if c == "(" and started and "".join(word).endswith("="):
                # An array, name=( ... ): its items are data, kept inside the assignment word.
                items = []
                i = scan(i + 1, ")", items)
                word.append("(" + " ".join(w for _, ws in items for w in ws) + ")")
                continue
            if c in OPERATORS:
                end_command()
                if c == "\n":
                    line += 1
                    i = skip_heredocs(i + 1)
                    cmd_line = line
                    continue
                if c == "(":
                    i = scan(i + 1, ")")
                    continue
                if c == ")" and closer != ")":
                    raise Unsupported(f"line {line}: a ')' without '(' (a `case` pattern?)")
                i += 1
                continue
            if c in " \t":
                end_word()
                if not words and word == [] and not started:
                    cmd_line = line
                i += 1
                continue
            word.append(c)
            started = True
            i += 1
        end_command()
        return i

    def dollar(i, word):
        """At a '$': the expansion; the commands inside $(...) and ${...:-$(...)} are scanned."""
        nonlocal line
        if text.startswith("$((", i):
            depth, j = 0, i + 1
            while j < n:
                depth += {"(": 1, ")": -1}.get(text[j], 0)
                j += 1
                if depth == 0:
                    break
            word.append("$")
            return j
        if text.startswith("$(", i):
            word.append("$")
            return scan(i + 2, ")")
        if text.startswith("${", i):
            word.append("$")
            j = i + 2
            while j < n and text[j] != "}":
                if text.startswith("$(", j):
                    j = scan(j + 2, ")")
                else:
                    j += 1
            return j + 1
        word.append("$")
        return i + 1

    scan(0, None)
    return commands


def bash_words(words, functions=()):
    """The programs a simple command calls: its command word after assignments and prefixes like
    `nice -n 5` or `xargs -I{}`, and X of -DCMAKE_..._COMPILER[_LAUNCHER]=X words."""
    calls = []
    for w in words:
        for m in re.finditer(r"-DCMAKE_[A-Z]+_COMPILER(?:_LAUNCHER)?=([^;\s)]+)", w):
            if not m.group(1).startswith("$"):
                calls.append(m.group(1))
    k = 0
    while k < len(words) and (words[k] in KEYWORDS or re.match(r"^[A-Za-z_][A-Za-z0-9_]*(\+)?=", words[k])):
        k += 1
    if k < len(words) and words[k] == "command" and k + 1 < len(words) and words[k + 1] in ("-v", "-V"):
        return calls  # a guard, not a call
    while k < len(words) and (words[k] in PREFIXES or words[k] == "$SUDO"):
        if words[k] in PROGRAMS:
            calls.append(words[k])  # nice, env, xargs, timeout: programs themselves
        k += 1
        while k < len(words) and (words[k].startswith("-") or words[k].isdigit() or "=" in words[k]):
            k += 1
    if k < len(words):
        w = words[k]
        if w and not w.startswith("$") and w not in BUILTINS and w not in functions and re.match(r"^[A-Za-z0-9_.+-]+$", w) \
                and not w.startswith("-"):
            calls.append(w)
    return calls


def python_calls(text):
    """[(line, program or module, kind)] of a Python file's imports and subprocess argv[0]s."""
    calls = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            calls += [(node.lineno, a.name.split(".")[0], "module") for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            calls.append((node.lineno, node.module.split(".")[0], "module"))
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and \
                isinstance(node.func.value, ast.Name) and node.func.value.id == "subprocess" and node.args:
            first = node.args[0]
            if isinstance(first, (ast.List, ast.Tuple)) and first.elts and isinstance(first.elts[0], ast.Constant):
                calls.append((node.lineno, str(first.elts[0].value), "program"))
    return calls


SCRIPT_PATH = re.compile(r"(?:^|[\s\"'=/}])((?:scripts|experiments|benchmarks|tests|python|\.ci)/[\w./-]+\.(?:sh|py))")


class Checker:
    def __init__(self, root):
        self.root = pathlib.Path(root)
        self.installed = install_deps_packages(self.root / "scripts" / "install-deps.sh")
        self.cache = {}

    def script_calls(self, relative, seen):
        """[(file:line, program, kind, guarded)] of a script and the scripts it runs."""
        if relative in seen:
            return []
        seen.add(relative)
        path = self.root / relative
        text = path.read_text(encoding="utf-8")
        out = []
        if relative.endswith(".py"):
            local = {p.stem for p in path.parent.glob("*.py")}
            for line, name, kind in python_calls(text):
                if kind == "module" and (name in sys.stdlib_module_names or name in local or name in PROJECT_MODULES):
                    continue
                guard = re.search(r"shutil\.which\(\s*[\"']" + re.escape(name) + r"[\"']", text)
                out.append((f"{relative}:{line}", name, kind, bool(guard and guard.start() < offset_of(text, line + 1))))
            return out
        out += self.text_calls(text, relative, seen)
        return out

    def text_calls(self, text, where, seen):
        try:
            commands = scan_bash(text)
        except Unsupported as e:
            return [(f"{where}", f"unsupported syntax: {e}", "error", False)]
        functions = set(re.findall(r"^\s*([A-Za-z_][A-Za-z0-9_-]*)\s*\(\)\s*\{", text, re.M))
        out = []
        for line, words in commands:
            for program in bash_words(words, functions):
                guard = re.search(r"command\s+-v\s+['\"]?" + re.escape(program) + r"\b", text)
                guarded = bool(guard and guard.start() < offset_of(text, line + 1))  # on the line or before
                out.append((f"{where}:{line}", program, "program", guarded))
            for w in words:
                for m in SCRIPT_PATH.finditer(" " + w):
                    if (self.root / m.group(1)).is_file():
                        out += self.script_calls(m.group(1), seen)
        return out

    def problems(self, name, calls):
        found = []
        for where, program, kind, guarded in calls:
            if kind == "error":
                found.append(f"{name}: {where}: {program}")
                continue
            table = MODULES if kind == "module" else PROGRAMS
            package = table.get(program)
            if package is None:
                found.append(f"{name}: {where}: calls {kind} `{program}`, which is not in the "
                             f"{'MODULES' if kind == 'module' else 'PROGRAMS'} table of scripts/check_make_tools.py "
                             f"(add it with its Debian package)")
            elif package not in BASE and package not in self.installed and not guarded:
                hint = f"shutil.which(\"{program}\")" if where.split(":")[0].endswith(".py") else f"command -v {program}"
                found.append(f"{name}: {where}: calls `{program}` (Debian package {package}), which "
                             f"scripts/install-deps.sh does not install and which is not guarded ({hint})")
        return found


def offset_of(text, line):
    """The index of the start of a 1-based line."""
    index = 0
    for _ in range(line - 1):
        index = text.find("\n", index) + 1
    return index


def install_deps_packages(path):
    """The packages of the `packages=( ... )` array of scripts/install-deps.sh."""
    text = path.read_text(encoding="utf-8")
    m = re.search(r"^packages=\($(.*?)^\)$", text, re.S | re.M)
    if not m:
        raise SystemExit(f"{path}: no packages=( ... ) array")
    return {word for line in m.group(1).splitlines() for word in line.split("#")[0].split()}


def makefile_targets(path):
    """{target: (prerequisites, [(line, recipe text)])} and the variable-expanded text of each line."""
    variables, targets, current = {}, {}, None
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if raw.startswith("\t") and current:
            targets[current][1].append((number, raw[1:].lstrip("@-+")))
            continue
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*)\s*(\?=|:=|=|\+=)\s*(.*)$", raw)
        if m:
            variables[m.group(1)] = (number, m.group(3))
            current = None
            continue
        m = re.match(r"^([A-Za-z0-9_.-]+)\s*:(?!=)\s*(.*)$", raw)
        if m:
            current = m.group(1) if not m.group(1).startswith(".") else None
            if current:
                targets[current] = (m.group(2).split(), [])
    return targets, variables


def expand(text, variables, depth=0):
    """Make's $(VAR) expanded, $(shell X) as the shell's $(X), $$ as $."""
    def one(m):
        name = m.group(1)
        if name.startswith("shell "):
            return "$(" + expand(name[6:], variables, depth + 1) + ")"
        if name in variables and depth < 10:
            return expand(variables[name][1], variables, depth + 1)
        return "$MAKEVAR"
    text = re.sub(r"(?<!\$)\$\(([^()]*(?:\([^()]*\))?[^()]*)\)", one, text)
    return text.replace("$$", "$")


def check(root, listing=None):
    """The problems; with listing (a list), also appends `target: program (package) file:line`."""
    root = pathlib.Path(root)
    checker = Checker(root)
    targets, variables = makefile_targets(root / "Makefile")
    problems, entry_points = [], []
    # Programs run while the Makefile is read ($(shell ...) in a variable) count for every target.
    shell_calls = []
    for name, (number, value) in variables.items():
        if "$(shell" in value:
            shell_calls += checker.text_calls(expand(value, variables), f"Makefile:{number} (variable {name})", set())
    for target in targets:
        calls, todo, done = list(shell_calls), [target], set()
        while todo:
            t = todo.pop()
            if t in done or t not in targets:
                continue
            done.add(t)
            prerequisites, recipe = targets[t]
            todo += prerequisites
            for number, line in recipe:
                calls += checker.text_calls(expand(line, variables), f"Makefile:{number}", set())
        entry_points.append((f"make {target}", calls))
    if (root / ".ci" / "run").is_file():
        entry_points.append((".ci/run", checker.script_calls(".ci/run", set())))
    for name, calls in entry_points:
        problems += checker.problems(name, calls)
        if listing is not None:
            for where, program, kind, guarded in calls:
                package = (MODULES if kind == "module" else PROGRAMS).get(program, "?")
                listing.append(f"{name}: {program} ({package}{', guarded' if guarded else ''}) {where}")
    return sorted(set(problems))


def main():
    args = [a for a in sys.argv[1:] if a != "--list"]
    root = args[0] if args else pathlib.Path(__file__).resolve().parents[1]
    listing = [] if "--list" in sys.argv else None
    problems = check(root, listing)
    for line in sorted(set(listing or [])):
        print(line)
    for p in problems:
        print(p)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
