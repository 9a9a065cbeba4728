#!/usr/bin/env python3
"""Size and stack report of the Crazyflie 2.x cross build, and the checks ctest runs on it.

  report.py report        flash/RAM per module and worst-case stack per entry point → JSON + text
  report.py check-budget  fails if the flight image exceeds the flash/RAM goals or its stack
  report.py check-heap    fails if any image links an allocator, exceptions or soft double,
                          and proves the link-time heap guard rejects a malloc call

Sizes. Two views per module (core/<area>, firmware, firmware/cf2, newlib, libgcc, ...):
  * linked: input sections the linker kept in cf2_flight.elf (from the map file, after
    --gc-sections) — what the flight image really carries;
  * compiled: text/data/bss of every object of the flight stack library before garbage
    collection (arm-none-eabi-size) — an upper bound that also counts code no image calls yet.
Flash = .isr_vector + .text + .rodata + ARM tables + init arrays + the .data load image.
RAM = .data + .bss + the reserved main stack (the linker script's .stack section).

Stack. Worst-case depth of an entry point = its own frame + the deepest callee chain:
  * frames come from GCC's -fstack-usage, carried in -fcallgraph-info=su (.ci files), for every
    function compiled here (all "static": the flight stack has no VLAs or alloca);
  * the call graph is the union of the .ci edges and the direct calls in the linked image's
    disassembly (bl / b.w to another function), which adds the calls the compiler emitted
    itself (memcpy for struct copies, libgcc helpers) and the library functions' own calls;
  * library functions (newlib libm/libc, libgcc) have no .su: their frame is read from the
    disassembly as the sum of every push / stmdb sp! / vpush / sub sp in the function — an
    over-estimate when a function has several shrink-wrapped prologues, never an under-estimate;
  * an indirect call (virtual call, function pointer) is charged the deepest function whose
    address is stored in a data section of the image (vtables, tables, init arrays);
  * recursion is reported; a cycle is counted once (the flight stack has none).
The main task's worst case is the reset handler's depth plus the deepest exception handler and
the exception frame with the FP context (26 words + alignment), since interrupts run on the
same stack and all share one priority (no nesting).
"""
import argparse
import json
import os
import re
import subprocess
import sys
from collections import defaultdict

EXC_FRAME_FP_BYTES = 26 * 4 + 4  # R0-R3, R12, LR, PC, xPSR, S0-S15, FPSCR, reserved; + align

# bitcraze's FreeRTOS task stacks (src/config/config.h, configMINIMAL_STACK_SIZE = 150 words):
# the stabilizer task runs controllerOutOfTree(), the system task runs controllerInit().
BITCRAZE_STABILIZER_STACK_BYTES = 3 * 150 * 4
BITCRAZE_SYSTEM_STACK_BYTES = 2 * 150 * 4
# What our code must leave of such a stack: the task's own frames down to the hook and the FP
# exception frame an interrupt pushes onto the task stack (104 B).
HOST_TASK_RESERVE_BYTES = 512

# Entry points reported besides the images' own: (label, demangled-name prefix, task stack the
# entry runs in or None).
ENTRY_POINTS = [
    ("vehicle tick (1 kHz)", "ns::fw::Vehicle::tick(", None),
    ("vehicle pose input", "ns::fw::Vehicle::onExternalPose(", None),
    ("vehicle setpoint input", "ns::fw::Vehicle::onSetpoint(", None),
    ("vehicle param write", "ns::fw::Vehicle::setParam(", None),
    ("CRTP uplink packet (router → services)", "ns::fw::CrtpRouter::handle(", None),
    ("CRTP router tick (log blocks, watchdogs)", "ns::fw::CrtpRouter::tick(", None),
    ("attitude step (500 Hz)", "ns::cf2::AttitudeStep::step(", None),
    ("position step (100 Hz)", "ns::cf2::PositionStep::step(", None),
    ("bitcraze OOT controller update, stabilizer task", "ns::cf2::OotController::update(",
     BITCRAZE_STABILIZER_STACK_BYTES),
    ("bitcraze OOT controller init, system task", "ns::cf2::OotController::init(",
     BITCRAZE_SYSTEM_STACK_BYTES),
]

FORBIDDEN_HEAP = ["malloc", "free", "calloc", "realloc", "_malloc_r", "_free_r", "_calloc_r",
                  "_realloc_r", "memalign", "_memalign_r", "_sbrk", "_sbrk_r", "__malloc_lock"]
FORBIDDEN_HEAP_RE = [r"^_Zn[wa]j", r"^__wrap_"]  # operator new / new[]; wrapped leftovers
FORBIDDEN_EXCEPTIONS = ["__cxa_throw", "__cxa_allocate_exception", "__gxx_personality_v0",
                        "_Unwind_Resume", "__cxa_begin_catch"]
SOFT_DOUBLE = ["__aeabi_dadd", "__aeabi_dsub", "__aeabi_dmul", "__aeabi_ddiv", "__aeabi_f2d",
               "__aeabi_d2f", "__aeabi_i2d", "__aeabi_d2iz", "__aeabi_dcmplt", "__aeabi_dcmpgt",
               "__aeabi_dcmpeq", "__aeabi_dcmple", "__aeabi_dcmpge", "__aeabi_dcmpun"]


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


# --- modules ------------------------------------------------------------------------------------

def module_of(path, root):
    """Module name of an object file path as the map file or the build tree names it."""
    p = path.replace("\\", "/")
    m = re.search(r"\(([^)]*)\)$", p)  # archive(member)
    archive = os.path.basename(p[: m.start()] if m else p)
    src = m.group(1) if m else p
    for prefix, mod in (("libc", "newlib libc"), ("libg", "newlib libc"), ("libm", "newlib libm"),
                        ("libgcc", "libgcc"), ("libstdc++", "libstdc++"), ("libsupc++", "libstdc++"),
                        ("librdimon", "libgloss"), ("libnosys", "libgloss")):
        if archive.startswith(prefix) and archive.endswith(".a"):
            return mod
    if archive == "libns_cf2_runtime.a" or "/ns_cf2_runtime.dir/" in "/" + src:
        return "firmware/cf2 (runtime)"
    in_flight_lib = archive == "libns_flight.a" or "/ns_flight.dir/" in "/" + src
    rel = None
    for r in (root.rstrip("/") + "/", root.strip("/") + "/"):
        i = src.rfind(r)
        if i >= 0:
            rel = src[i + len(r):]
            break
    if rel is None:
        j = src.find(".dir/")
        rel = src[j + 5:] if j >= 0 else os.path.basename(src)
    rel = re.sub(r"\.(obj|o)$", "", rel)
    parts = rel.split("/")
    if parts[0] == "core" and len(parts) > 2:
        return "core/" + parts[1]
    if parts[0] == "firmware":
        if len(parts) > 3 and parts[1] == "cf2" and parts[2] == "bitcraze":
            return "firmware/cf2/bitcraze"
        if len(parts) > 2 and parts[1] in ("services", "cf2"):
            return "firmware/" + parts[1]
        return "firmware"
    if in_flight_lib:  # sources of the cross project's own directory
        return "firmware/cf2/bitcraze" if parts[0] == "bitcraze" else "firmware/cf2"
    if ".dir/" in src:
        return "firmware/cf2 (image)"
    return "other"


# --- map file -------------------------------------------------------------------------------------

FLASH_SECTIONS = {".isr_vector", ".text", ".rodata", ".ARM.extab", ".ARM.exidx", ".preinit_array",
                  ".init_array", ".fini_array"}


def parse_map(path, root):
    """Per module: bytes per output section kind, from the input sections the linker kept."""
    with open(path) as f:
        lines = f.read().splitlines()
    try:
        start = lines.index("Linker script and memory map")
    except ValueError:
        start = 0
    out_sec = None
    pending = None
    per = defaultdict(lambda: defaultdict(int))
    out_sizes = {}
    in_re = re.compile(r"^ (\S+)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$")
    cont_re = re.compile(r"^\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S.*)$")
    outsec_re = re.compile(r"^(\.\S+)\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)")
    for line in lines[start:]:
        m = outsec_re.match(line)
        if m:
            out_sec = m.group(1)
            out_sizes[out_sec] = (int(m.group(2), 16), int(m.group(3), 16))
            pending = None
            continue
        if re.match(r"^\.\S+$", line):  # output section name alone on its line
            out_sec = line.strip()
            pending = None
            continue
        if out_sec is None:
            continue
        if line.startswith(" *fill*"):
            parts = line.split()
            if len(parts) >= 3 and out_sec != ".stack":  # the stack is its own row
                per["(alignment fill)"][out_sec] += int(parts[2], 16)
            continue
        m = in_re.match(line)
        if m and not m.group(1).startswith("*"):
            size = int(m.group(3), 16)
            if size:
                per[module_of(m.group(4), root)][out_sec] += size
            pending = None
            continue
        if re.match(r"^ \.\S+$", line):
            pending = line.strip()
            continue
        m = cont_re.match(line)
        if m and pending is not None:
            size = int(m.group(2), 16)
            if size:
                per[module_of(m.group(3), root)][out_sec] += size
            pending = None
    return per, out_sizes


def summarise_modules(per):
    rows = []
    for mod, secs in per.items():
        flash_only = sum(v for s, v in secs.items() if s in FLASH_SECTIONS)
        data = secs.get(".data", 0)
        bss = secs.get(".bss", 0) + secs.get(".stack", 0)
        row = {
            "module": mod,
            "text": secs.get(".text", 0) + secs.get(".isr_vector", 0),
            "rodata": sum(v for s, v in secs.items()
                          if s in FLASH_SECTIONS and s not in (".text", ".isr_vector")),
            "data": data,
            "bss": bss,
            "flash": flash_only + data,
            "ram": data + bss,
        }
        if row["flash"] or row["ram"]:
            rows.append(row)
    rows.sort(key=lambda r: (-r["flash"], r["module"]))
    return rows


def compiled_modules(size_tool, lib_dir, root):
    objs = []
    for dirpath, _, files in os.walk(lib_dir):
        for fn in files:
            if fn.endswith(".obj") or fn.endswith(".o"):
                objs.append(os.path.join(dirpath, fn))
    per = defaultdict(lambda: [0, 0, 0])
    if not objs:
        return []
    out = run([size_tool] + sorted(objs))
    for line in out.splitlines()[1:]:
        parts = line.split()
        if len(parts) < 6:
            continue
        text, data, bss = int(parts[0]), int(parts[1]), int(parts[2])
        mod = module_of(parts[5], root)
        per[mod][0] += text
        per[mod][1] += data
        per[mod][2] += bss
    rows = [{"module": m, "text": v[0], "data": v[1], "bss": v[2]} for m, v in per.items()]
    rows.sort(key=lambda r: (-r["text"], r["module"]))
    return rows


# --- call graph -----------------------------------------------------------------------------------

class CallGraph:
    def __init__(self):
        self.frame = {}        # function id → own frame (bytes)
        self.name = {}         # function id → demangled name
        self.callees = defaultdict(set)
        self.indirect_sites = defaultdict(list)  # function id → [(file, line, col)] from .ci
        self.indirect_disasm = set()   # functions with a blx/bx through a register
        self.virtual_targets = defaultdict(set)  # method name → functions in some vtable
        self.pointer_targets = set()   # other functions whose address is stored in data
        self.init_targets = set()      # address in .init_array: called by the startup code only
        self.vectors = []              # exception handlers from the vector table, in order
        self._lines = {}
        self.source = {}       # function id → "su" | "disasm"

    @staticmethod
    def key(title):
        """Graph key: the assembler name without the file prefix .ci gives local functions."""
        # A leading '*' marks a name given by an asm label (startup.cpp's call to main).
        return title.rsplit(":", 1)[-1].lstrip("*")

    def add_ci_dirs(self, objects_dirs):
        for d in objects_dirs:
            self.add_ci_dir(d)

    def add_ci_dir(self, objects_dir):
        node_re = re.compile(r'node: \{ title: "([^"]*)" label: "([^"]*)"')
        edge_re = re.compile(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
        for dirpath, _, files in os.walk(objects_dir):
            for fn in files:
                if not fn.endswith(".ci"):
                    continue
                with open(os.path.join(dirpath, fn)) as f:
                    text = f.read()
                for m in node_re.finditer(text):
                    k = self.key(m.group(1))
                    label = m.group(2).split("\\n")
                    sm = re.search(r"(\d+) bytes \(([a-z,]+)\)", m.group(2))
                    if sm:
                        frame = int(sm.group(1))
                        # Same-named local functions in several files: keep the larger frame.
                        if frame >= self.frame.get(k, -1):
                            self.frame[k] = frame
                            self.source[k] = "su"
                        self.name.setdefault(k, label[0])
                    else:
                        self.name.setdefault(k, label[0].replace("__builtin_", ""))
                for m in edge_re.finditer(text):
                    s, t = self.key(m.group(1)), self.key(m.group(2))
                    if t == "__indirect_call":
                        lm = re.search(r'label: "([^"]*):(\d+):(\d+)"', m.group(0) + text[m.end():m.end() + 400])
                        if lm:
                            self.indirect_sites[s].append((lm.group(1), int(lm.group(2)), int(lm.group(3))))
                        else:
                            self.indirect_sites[s].append(None)
                    else:
                        self.callees[s].add(t)

    def add_elf(self, objdump, nm, elf):
        """Direct calls and, for functions without .su data, frames from the disassembly."""
        text = run([objdump, "-d", "--no-show-raw-insn", elf])
        fn_re = re.compile(r"^([0-9a-f]+) <(.+)>:$")
        ins_re = re.compile(r"^\s+([0-9a-f]+):\s+([a-z][a-z0-9.]*)\s*(.*)$")
        funcs = []  # (start, name, [(mnemonic, operands)])
        for line in text.splitlines():
            m = fn_re.match(line)
            if m:
                funcs.append((int(m.group(1), 16), m.group(2), []))
                continue
            m = ins_re.match(line)
            if m and funcs:
                funcs[-1][2].append((m.group(2), m.group(3)))
        addr_name = {}
        for start, name, _ in funcs:
            addr_name[start] = name
        for _, name, insns in funcs:
            frame = 0
            for mn, ops in insns:
                base = mn.split(".")[0]
                if base == "push" or (base == "stmdb" and ops.startswith("sp!")):
                    frame += 4 * count_regs(ops)
                elif base == "vpush":
                    frame += count_vregs(ops)
                elif base in ("sub", "subw") and re.match(r"sp,\s*(sp,\s*)?#", ops):
                    frame += int(re.search(r"#(\d+)", ops).group(1))
                target = branch_target(mn, ops)
                if target is not None:
                    tname = target[1]
                    if tname != name and "+0x" not in tname:
                        self.callees[name].add(tname)
                elif base in ("blx", "bx") and re.match(r"r\d+|ip|sl|fp", ops) and ops != "lr":
                    self.indirect_disasm.add(name)
            if name not in self.frame:
                self.frame[name] = frame
                self.source[name] = "disasm"
        self.add_indirect_targets(objdump, nm, elf, addr_name)

    def add_indirect_targets(self, objdump, nm, elf, addr_name):
        """Functions whose (thumb) address sits in data: vtable slots (by method name) and other
        pointers (tables of function pointers, lambdas converted to pointers)."""
        def words_of(sections):
            try:
                args = [objdump, "-s"]
                for sec in sections:
                    args += ["-j", sec]
                dump = run(args + [elf])
            except subprocess.CalledProcessError:
                return []
            words = []
            for line in dump.splitlines():
                m = re.match(r"^ ([0-9a-f]{4,8}) ((?:[0-9a-f]{1,8} ?){1,4})", line)
                if not m:
                    continue
                addr = int(m.group(1), 16)
                for i, w in enumerate(m.group(2).split()):
                    if len(w) == 8:
                        words.append((addr + 4 * i, int.from_bytes(bytes.fromhex(w), "little")))
            return words

        def fn_at(w):
            return addr_name.get(w & ~1) if w & 1 else None

        vtables = []
        for line in run([nm, "-S", elf]).splitlines():
            parts = line.split()
            if len(parts) == 4 and parts[3].startswith("_ZTV"):
                vtables.append((int(parts[0], 16), int(parts[1], 16)))
        for addr, w in words_of([".rodata", ".data"]):
            f = fn_at(w)
            if f is None:
                continue
            if any(a <= addr < a + n for a, n in vtables):
                self.virtual_targets[method_of(self.pretty(f))].add(f)
            else:
                self.pointer_targets.add(f)
        self.init_targets |= {f for _, w in words_of([".init_array", ".preinit_array"])
                              if (f := fn_at(w))}
        vec = [w for _, w in words_of([".isr_vector"])]
        self.vectors = [f for w in vec[1:] if (f := fn_at(w))]  # word 0 is the initial SP

    def callee_name(self, site):
        """The identifier called at a .ci call site (the column points at the '(')."""
        if site is None:
            return None
        path, line, col = site
        if path not in self._lines:
            try:
                with open(path) as f:
                    self._lines[path] = f.read().splitlines()
            except OSError:
                self._lines[path] = []
        lines = self._lines[path]
        if not 0 < line <= len(lines):
            return None
        m = re.search(r"([A-Za-z_]\w*)\s*(<[^<>]*>)?\s*$", lines[line - 1][: col - 1])
        return m.group(1) if m else None

    def indirect_callees(self, entry):
        """Possible targets of `entry`'s indirect calls: a virtual call goes to the functions
        in vtable slots with the called method's name; any other indirect call to the
        address-taken functions outside vtables."""
        if entry == "ns_cf2_start":
            return set(self.init_targets)
        out = set()
        sites = self.indirect_sites.get(entry)
        if sites is None:
            if entry in self.indirect_disasm:  # library code: no call-site information
                out |= self.pointer_targets
                for fs in self.virtual_targets.values():
                    out |= fs
            return out
        for site in sites:
            name = self.callee_name(site)
            if name is not None and name in self.virtual_targets:
                out |= self.virtual_targets[name]
            else:
                out |= self.pointer_targets
        return out

    def worst(self, entry, stack=None, memo=None):
        """(depth, path, recursive, unknown) of the deepest chain from `entry`."""
        if memo is None:
            memo = {}
        if stack is None:
            stack = []
        if entry in memo:
            return memo[entry]
        if entry in stack:
            return (0, [], True, set())
        stack.append(entry)
        own = self.frame.get(entry)
        unknown = set()
        if own is None:
            unknown.add(entry)
            own = 0
        best = (0, [], False, set())
        recursive = False
        callees = set(self.callees.get(entry, ())) | self.indirect_callees(entry)
        for c in sorted(callees):
            d = self.worst(c, stack, memo)
            recursive = recursive or d[2]
            unknown |= d[3]
            if d[0] > best[0]:
                best = d
        stack.pop()
        result = (own + best[0], [entry] + best[1], recursive, unknown)
        if not recursive:
            memo[entry] = result
        return result

    def find(self, prefix):
        pat = re.compile(r"(^|[\s&*])" + re.escape(prefix))
        return sorted(k for k, n in self.name.items() if pat.search(n))

    def pretty(self, k):
        n = self.name.get(k, k)
        # GCC labels static-initialiser nodes with a truncated "(static initializers for …)".
        return k if n.endswith(")") and "(" not in n else n


def method_of(name):
    """Unqualified function name of a demangled signature ("void ns::A::f(int)" → "f")."""
    head = name.split("(")[0]
    return head.split("::")[-1].split(" ")[-1]


def count_regs(ops):
    m = re.search(r"\{([^}]*)\}", ops)
    if not m:
        return 0
    n = 0
    for r in m.group(1).split(","):
        r = r.strip()
        if "-" in r:
            a, b = r.split("-")
            n += int(re.sub(r"\D", "", b)) - int(re.sub(r"\D", "", a)) + 1
        elif r:
            n += 1
    return n


def count_vregs(ops):
    m = re.search(r"\{([^}]*)\}", ops)
    if not m:
        return 0
    size = 8 if "d" in m.group(1) else 4
    return size * count_regs(ops)


def branch_target(mn, ops):
    base = mn.split(".")[0]
    if base not in ("bl", "b", "beq", "bne", "bcs", "bcc", "bmi", "bpl", "bvs", "bvc", "bhi",
                    "bls", "bge", "blt", "bgt", "ble", "bhs", "blo"):
        return None
    m = re.match(r"([0-9a-f]+) <([^>]+)>", ops)
    if not m:
        return None
    name = m.group(2)
    if base != "bl" and "+0x" in name:
        return None  # a branch inside a function
    return int(m.group(1), 16), name


# --- commands -------------------------------------------------------------------------------------

def cmd_report(a):
    per, out_sizes = parse_map(a.map, a.root)
    stack_reserved = out_sizes.get(".stack", (0, 0))[1]
    if stack_reserved:
        per["(main stack)"][".stack"] = stack_reserved
    modules = summarise_modules(per)
    flash = sum(r["flash"] for r in modules)
    ram = sum(r["ram"] for r in modules)

    g = CallGraph()
    g.add_ci_dirs(a.objects_dir)
    g.add_elf(a.objdump, a.nm, a.elf)

    entries = []
    reset = g.worst("Reset_Handler")
    handlers = sorted(set(h for h in g.vectors if h != "Reset_Handler"))
    worst_isr = (0, [], False, set())
    for h in handlers:
        d = g.worst(h)
        if d[0] > worst_isr[0]:
            worst_isr = d
    main_worst = reset[0] + worst_isr[0] + EXC_FRAME_FP_BYTES

    def entry_row(label, key, d, budget=None):
        row = {"entry": label, "function": g.pretty(key), "worst_bytes": d[0],
               "path": [g.pretty(p) for p in d[1]], "recursive": d[2],
               "unknown_callees": sorted(g.pretty(u) for u in d[3])}
        if budget is not None:
            row["budget_bytes"] = budget
        return row

    entries.append(entry_row("main task: reset → flight loop", "Reset_Handler", reset))
    if worst_isr[1]:
        entries.append(entry_row("deepest exception handler", worst_isr[1][0], worst_isr))
    for label, prefix, budget in ENTRY_POINTS:
        keys = g.find(prefix)
        if not keys:
            continue
        best = None
        for k in keys:
            d = g.worst(k)
            if best is None or d[0] > best[1][0]:
                best = (k, d)
        entries.append(entry_row(label, best[0], best[1], budget))

    report = {
        "image": os.path.basename(a.elf),
        "flash_bytes": flash,
        "ram_bytes": ram,
        "ram_static_bytes": ram - stack_reserved,
        "stack_reserved_bytes": stack_reserved,
        "main_stack_worst_bytes": main_worst,
        "exception_frame_bytes": EXC_FRAME_FP_BYTES,
        "modules_linked": modules,
        "modules_compiled": compiled_modules(a.size, a.library_objects, a.root),
        "stack": entries,
        "indirect_targets": {"virtual": sum(len(v) for v in g.virtual_targets.values()),
                             "pointer": len(g.pointer_targets)},
        "goals": {"flash_bytes": 200 * 1024, "ram_bytes": 48 * 1024},
    }
    with open(a.json, "w") as f:
        json.dump(report, f, indent=2)
        f.write("\n")
    text = format_report(report)
    with open(a.text, "w") as f:
        f.write(text)
    sys.stdout.write(text)
    return 0


def format_report(r):
    kb = lambda b: f"{b:7d}"
    out = [f"cf2 size report: {r['image']} (flash {r['flash_bytes']} B = {r['flash_bytes'] / 1024:.1f} KB"
           f" of goal 200 KB; RAM {r['ram_bytes']} B = {r['ram_bytes'] / 1024:.1f} KB of goal 48 KB,"
           f" of which main stack {r['stack_reserved_bytes']} B)",
           "",
           "linked into the image (after --gc-sections), bytes:",
           f"  {'module':28} {'text':>7} {'rodata':>7} {'data':>7} {'bss':>7} {'flash':>7} {'ram':>7}"]
    for m in r["modules_linked"]:
        out.append(f"  {m['module']:28} {kb(m['text'])} {kb(m['rodata'])} {kb(m['data'])}"
                   f" {kb(m['bss'])} {kb(m['flash'])} {kb(m['ram'])}")
    out += ["", "compiled flight stack library (before garbage collection), bytes:",
            f"  {'module':28} {'text':>7} {'data':>7} {'bss':>7}"]
    for m in r["modules_compiled"]:
        out.append(f"  {m['module']:28} {kb(m['text'])} {kb(m['data'])} {kb(m['bss'])}")
    out += ["", f"worst-case stack (bytes); main stack worst case = reset chain + deepest handler +"
                f" {r['exception_frame_bytes']} B exception frame = {r['main_stack_worst_bytes']}"
                f" of {r['stack_reserved_bytes']} reserved:"]
    for e in r["stack"]:
        extra = ""
        if "budget_bytes" in e:
            extra = f" (task stack {e['budget_bytes']})"
        flags = []
        if e["recursive"]:
            flags.append("RECURSIVE")
        if e["unknown_callees"]:
            flags.append("unknown: " + ", ".join(e["unknown_callees"][:4]))
        out.append(f"  {e['worst_bytes']:6}  {e['entry']}{extra}" + (f"  [{'; '.join(flags)}]" if flags else ""))
        chain = " → ".join(short(p) for p in e["path"][:8])
        out.append(f"          via {chain}")
    out.append("")
    return "\n".join(out)


def short(name):
    if name.startswith("(static initializers"):
        return "static initializers"
    name = re.sub(r"\(.*", "", name)
    return name.split(" ")[-1]


def cmd_check_budget(a):
    with open(a.json) as f:
        r = json.load(f)
    fails = []
    if r["flash_bytes"] > a.flash_max_kb * 1024:
        fails.append(f"flash {r['flash_bytes']} B > {a.flash_max_kb} KB")
    if r["ram_bytes"] > a.ram_max_kb * 1024:
        fails.append(f"RAM {r['ram_bytes']} B > {a.ram_max_kb} KB")
    if r["main_stack_worst_bytes"] > r["stack_reserved_bytes"]:
        fails.append(f"main stack worst case {r['main_stack_worst_bytes']} B > reserved"
                     f" {r['stack_reserved_bytes']} B")
    for e in r["stack"]:
        if e["recursive"]:
            fails.append(f"recursion under {e['entry']}")
        if "budget_bytes" in e and e["worst_bytes"] > e["budget_bytes"] - HOST_TASK_RESERVE_BYTES:
            fails.append(f"{e['entry']} needs {e['worst_bytes']} B: leaves less than "
                         f"{HOST_TASK_RESERVE_BYTES} B of the {e['budget_bytes']} B task stack it "
                         "runs in for the task's own frames and the exception frame")
    print(f"flash {r['flash_bytes']} B (goal {a.flash_max_kb} KB), RAM {r['ram_bytes']} B (goal"
          f" {a.ram_max_kb} KB), main stack worst {r['main_stack_worst_bytes']} /"
          f" {r['stack_reserved_bytes']} B")
    for e in r["stack"]:
        print(f"  {e['worst_bytes']:6} B  {e['entry']}")
    for msg in fails:
        print("FAIL:", msg)
    return 1 if fails else 0


def cmd_check_heap(a):
    fails = []
    for elf in a.elf:
        syms = set()
        for line in run([a.nm, elf]).splitlines():
            parts = line.split()
            if parts:
                syms.add(parts[-1])
        bad = [s for s in FORBIDDEN_HEAP if s in syms]
        bad += [s for s in syms if any(re.match(p, s) for p in FORBIDDEN_HEAP_RE)]
        bad += [s for s in FORBIDDEN_EXCEPTIONS if s in syms]
        dbl = [s for s in SOFT_DOUBLE if s in syms]
        name = os.path.basename(elf)
        if bad:
            fails.append(f"{name} links {sorted(bad)}")
        if dbl:
            fails.append(f"{name} links soft-float double helpers {sorted(dbl)}")
        print(f"{name}: {len(syms)} symbols, no allocator / exceptions / soft double:"
              f" {'yes' if not bad and not dbl else 'NO'}")
    if a.probe_target:
        probe = subprocess.run([a.cmake, "--build", a.cf2_build, "--target", a.probe_target],
                               capture_output=True, text=True)
        out = probe.stdout + probe.stderr
        if probe.returncode == 0:
            fails.append(f"{a.probe_target} (calls malloc) linked: the heap guard is not active")
        elif "__wrap_malloc" not in out:
            fails.append(f"{a.probe_target} failed to build, but not because of the heap guard:\n{out}")
        else:
            print(f"{a.probe_target}: link refused as it must ({out.count('__wrap_malloc')}"
                  " references to __wrap_malloc)")
    for msg in fails:
        print("FAIL:", msg)
    return 1 if fails else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("report")
    r.add_argument("--map", required=True)
    r.add_argument("--elf", required=True)
    r.add_argument("--objdump", required=True)
    r.add_argument("--nm", required=True)
    r.add_argument("--size", required=True)
    r.add_argument("--objects-dir", action="append", required=True,
                   help="object directory whose .ci files describe the image (repeat)")
    r.add_argument("--library-objects", required=True,
                   help="object directory of the flight stack library (compiled sizes)")
    r.add_argument("--root", required=True)
    r.add_argument("--json", required=True)
    r.add_argument("--text", required=True)
    b = sub.add_parser("check-budget")
    b.add_argument("--json", required=True)
    b.add_argument("--flash-max-kb", type=float, default=200)
    b.add_argument("--ram-max-kb", type=float, default=48)
    h = sub.add_parser("check-heap")
    h.add_argument("--nm", required=True)
    h.add_argument("--elf", action="append", required=True)
    h.add_argument("--cmake")
    h.add_argument("--cf2-build")
    h.add_argument("--probe-target")
    a = ap.parse_args()
    return {"report": cmd_report, "check-budget": cmd_check_budget, "check-heap": cmd_check_heap}[a.cmd](a)


if __name__ == "__main__":
    sys.exit(main())
