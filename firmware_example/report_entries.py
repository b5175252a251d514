"""What the firmware report measures: one row per estimator, one per budget.

The generic parts of the report (code attribution, stack depths, the
instruction tables, the budgets) read these two tables; a new estimator
(for example fault detection and exclusion with 0, 1 or 2 exclusions) is one
:class:`Entry` row here plus its windows in ``bench_main.c``, and a new
budget is one :class:`Budget` row.

Bench windows: ``bench_main.c`` prints ``window <label> m=<M> k=<count>
stack=<bytes>`` for every measured call; an entry's ``oneshot_window`` and
``solve_window`` name its labels, ``counts`` the ``k=`` values it runs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Tuple

M_LIST = (4, 8, 20, 32)       # UAV counts the bench runs (float32)
BUDGET_M = 20                 # the M of every instruction budget
PRECISIONS = ("f32", "f64")


@dataclass(frozen=True)
class Entry:
    """One estimator as the bench calls it."""

    name: str                   # C stem: aoa_<name>_<p> (one-shot), aoa_solve_<name>_<p>
    title: str                  # for people: "MSD-LS"
    oneshot_window: str         # bench label of the one-shot call
    solve_window: Optional[str] = None  # bench label of the solve on a filled state
    count: str = ""             # letter of the count option: "K", "P"; "" = none
    counts: Tuple[int, ...] = (0,)      # the bench's k= values
    split_count: int = 0        # the count whose per-function split is reported
    base: bool = False          # MSD-LS / CIS: code split among them ("only" / shared)
    has_solve_symbol: bool = True       # aoa_solve_<name>_<p> exists
    sized: bool = False         # the one-shot is a header macro passing the
                                # caller's capacity to aoa_<name>_sized_<p>
    solve_sized: bool = False   # the solve too (aoa_solve_<name>_sized_<p>)

    def oneshot(self, prec: str) -> str:
        """The one-shot's symbol (what the macro of aoa3d.h calls)."""
        return f"aoa_{self.name}{'_sized' if self.sized else ''}_{prec}"

    def solve(self, prec: str) -> Optional[str]:
        sized = "_sized" if self.solve_sized else ""
        return (f"aoa_solve_{self.name}{sized}_{prec}" if self.has_solve_symbol
                else None)

    def symbols(self, prec: str) -> Tuple[str, ...]:
        """Entry points of this estimator in one precision."""
        s = self.solve(prec)
        return (self.oneshot(prec),) + ((s,) if s else ())

    def label(self, k: int) -> str:
        """'CIS K=3', or 'MSD-LS' for an estimator without a count."""
        return f"{self.title} {self.count}={k}" if self.count else self.title


ENTRIES: Tuple[Entry, ...] = (
    Entry("msd_ls", "MSD-LS", "msd_oneshot", "solve_msd_ls", base=True),
    Entry("cis", "CIS", "cis_oneshot", "solve_cis", count="K", counts=(1, 3, 5),
          split_count=3, base=True, sized=True),
    Entry("msd_wls", "MSD-WLS", "wls_oneshot", "solve_msd_wls", count="P",
          counts=(0, 1, 2), split_count=1, sized=True),
    # FDE: k= is the number of exclusions made (0, 1, 2; P = 1,
    # max_exclusions = 2), on a scene with that many faulty bearings.
    Entry("fde", "FDE", "fde_oneshot", "solve_fde", count="excl",
          counts=(0, 1, 2), split_count=1, sized=True, solve_sized=True),
    # Direction-vector input: measured once aoa_msd_ls_dir_f32 exists and
    # bench_main.c has a "msd_dir_oneshot" window; the state form reuses
    # aoa_solve_msd_ls, so there is no solve symbol of its own.
    Entry("msd_ls_dir", "MSD-LS (direction)", "msd_dir_oneshot",
          has_solve_symbol=False),
)
ENTRY = {e.name: e for e in ENTRIES}

# The tracker's bench windows (bench_main.c "trk_*"; "_f64": the same in
# double), in report order, with what each measures; and its entry points.
TRACKER_WINDOWS: Tuple[Tuple[str, str], ...] = (
    ("trk_update", "predict + update, one bearing from angles (`aoa_track_update`)"),
    ("trk_update_dir", "predict + update, one bearing as a direction vector "
                       "(`aoa_track_update_dir`)"),
    ("trk_gated", "predict + a gated bearing (`aoa_track_update`, AOA_ERR_GATED)"),
    ("trk_predict", "predict alone (`aoa_track_predict`)"),
    ("trk_start", "bootstrap: MSD-WLS P = 1 over 4 bearings + start "
                  "(`aoa_track_start_wls`)"),
)
TRACKER_SYMBOLS = ("init", "start_wls", "predict", "update", "update_dir")
# aoa_init_<p> (what the aoa_reset_<p> macro calls), aoa_add_<p>
INCREMENTAL = ("init", "add")


# ------------------------------------------------------------- budgets --

@dataclass(frozen=True)
class Insns:
    """Instructions of one window at M = BUDGET_M (float32)."""

    entry: str
    form: str = "one_shot"      # "one_shot", "solve" or "add_plus_solve"
    count: int = 0

    @property
    def needs(self) -> Tuple[str, ...]:
        return (self.entry,)


@dataclass(frozen=True)
class Cycles(Insns):
    """Estimated Cortex-M4 cycles of one window at M = BUDGET_M (float32), an
    interval [LOW, HIGH] (cycle_model.py); a budget is met when HIGH is.
    The same window as Insns names; only what is measured differs."""


@dataclass(frozen=True)
class Ratio:
    """Instruction ratio of two windows."""

    num: Insns
    den: Insns

    @property
    def needs(self) -> Tuple[str, ...]:
        return self.num.needs + self.den.needs


@dataclass(frozen=True)
class Code:
    """Core code bytes of the image the estimators link (+ aoa_status_name)."""

    entries: Tuple[str, ...]
    prec: str = "f32"
    status_name: bool = True
    source: str = "nm"          # "nm" (functions reached) or "map" (aoa3d_example)

    @property
    def needs(self) -> Tuple[str, ...]:
        return self.entries


@dataclass(frozen=True)
class Stack:
    """Worst-case static stack over the estimators' entry points (+ add/reset)."""

    entries: Tuple[str, ...]
    prec: str = "f32"

    @property
    def needs(self) -> Tuple[str, ...]:
        return self.entries


@dataclass(frozen=True)
class Track:
    """A tracker figure (report_analyse.tracker_facts): "insns", the worst
    float32 instruction count of a bench window over its bearings; "stack",
    the static worst-case stack over the tracker's float32 entry points."""

    kind: str
    window: str = ""

    @property
    def needs(self) -> Tuple[str, ...]:
        return ()


@dataclass(frozen=True)
class Budget:
    key: str        # names the estimator, M=20 and one-shot / direction where it applies
    limit: float
    measure: object  # Insns, Cycles, Ratio, Code or Stack


_M = f"M={BUDGET_M}"
# The M4F budgets (float32, -O2): time in estimated Cortex-M4 cycles
# (cycle_model.py, zero wait states; met when the HIGH end is), CIS's
# still in instructions.
BUDGETS: Tuple[Budget, ...] = (
    Budget(f"MSD-LS {_M} one-shot from angles, f32 cycles", 2800, Cycles("msd_ls")),
    Budget(f"MSD-LS {_M} direction one-shot, f32 cycles", 1500, Cycles("msd_ls_dir")),
    Budget(f"CIS K=3 {_M} one-shot, f32 instructions", 5000, Insns("cis", count=3)),
    Budget(f"MSD-WLS P=1 {_M} one-shot, f32 cycles", 5500, Cycles("msd_wls", count=1)),
    Budget(f"FDE P=1 one exclusion {_M} one-shot, f32 cycles", 14000,
           Cycles("fde", count=1)),
    Budget("code MSD-LS + CIS f32, with aoa_status_name (bytes)", 4096,
           Code(("msd_ls", "cis"))),
    Budget("worst-case stack MSD-LS + CIS f32, static (bytes)", 256,
           Stack(("msd_ls", "cis"))),
)
# The tracker (aoa_track_*; issue 24 item 5): float32, one bearing per call.
BUDGETS += (
    Budget("tracker predict + update, one bearing from angles, f32 instructions "
           "(worst of the bench's bearings)", 1500, Track("insns", "trk_update")),
    Budget("tracker predict + update, one bearing as a vector (update_dir), f32 instructions "
           "(worst of the bench's bearings)", 1500, Track("insns", "trk_update_dir")),
    Budget("worst-case stack of a tracker call f32 (init, start, predict, update), "
           "static (bytes)", 512, Track("stack")),
)
# Further comparisons with the same limits (other forms, precisions, images).
COMPARISONS: Tuple[Budget, ...] = (
    # the instruction budgets the cycle budgets replaced
    Budget(f"MSD-LS {_M} one-shot from angles, f32 instructions", 3000, Insns("msd_ls")),
    Budget(f"MSD-LS {_M} direction one-shot, f32 instructions", 2000, Insns("msd_ls_dir")),
    Budget(f"MSD-WLS P=1 {_M} one-shot / MSD-LS {_M} one-shot, f32 instruction ratio", 2.0,
           Ratio(Insns("msd_wls", count=1), Insns("msd_ls"))),
    Budget(f"MSD-LS {_M} reset + adds + solve, f32 instructions", 3000,
           Insns("msd_ls", "add_plus_solve")),
    Budget(f"CIS K=3 {_M} solve on a filled state, f32 instructions", 5000,
           Insns("cis", "solve", 3)),
    Budget(f"MSD-WLS P=1 {_M} solve / MSD-LS {_M} solve, f32 instruction ratio", 2.0,
           Ratio(Insns("msd_wls", "solve", 1), Insns("msd_ls", "solve"))),
    Budget(f"MSD-WLS P=1 {_M} adds + solve / MSD-LS {_M} adds + solve, f32 instruction ratio",
           2.0, Ratio(Insns("msd_wls", "add_plus_solve", 1), Insns("msd_ls", "add_plus_solve"))),
    # The flight-controller image also runs the boot-time self-test, which
    # links every f32 estimator it checks (its own cost: "selftest" in
    # footprint.json); the nm-based budget above is MSD-LS + CIS alone.
    Budget("code of the flight-controller image (MSD-LS + CIS + boot self-test), "
           ".text+.rodata from the map (bytes)",
           4096, Code(("msd_ls", "cis"), source="map")),
    Budget("code MSD-LS + CIS f64, without runtime (bytes)", 4096,
           Code(("msd_ls", "cis"), prec="f64", status_name=False)),
    Budget("worst-case stack MSD-LS + CIS f64, static (bytes)", 256,
           Stack(("msd_ls", "cis"), prec="f64")),
    Budget("worst-case stack MSD-WLS f32, static (bytes)", 256, Stack(("msd_wls",))),
)
