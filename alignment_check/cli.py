"""Command line: the only place that prints, reads argv or exits.

stdout is the product (findings, JSON, tables); stderr is for people (progress, notes, errors).
Exit codes: 0 no error-level finding, 1 at least one, 2 usage/ruleset error or an unreadable
input (2 wins over 1).
"""

from __future__ import annotations

import argparse
import os
import sys
import time

from . import __version__
from .errors import AlignCheckError, ConfigError, UsageError

SUBCOMMANDS = ("simulate", "derive", "calibrate", "rulesets", "vehicles", "rules")

# Bounds of the numbers an option may give; beyond them the option is refused (a NaN speed
# never ends a simulation, a negative count means nothing). Sanity bounds, not limits of a
# standard: no road's design speed is near 200 km/h (JTG D20's highest is 120), no profile is
# longer than 2000 km (the readers' bound), no drawing scale beyond 10⁹ either way.
MAX_SPEED_KMH = 200.0
MAX_STATION_M = 2_000_000.0
SCALE_RANGE = (1e-9, 1e9)
MAX_JOBS = 1024


def _number(low: float | None = None, high: float | None = None, *, above: float | None = None,
            whole: bool = False):
    """An argparse type: a finite number within [low, high] (and > ``above``), else refused."""
    import math

    def parse(text: str):
        try:
            value = int(text) if whole else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a {'whole ' if whole else ''}number") from None
        if not math.isfinite(value) or (low is not None and value < low) or (high is not None and value > high) \
                or (above is not None and value <= above):
            lo = f"> {above:g}" if above is not None else (f">= {low:g}" if low is not None else "")
            hi = f"<= {high:g}" if high is not None else ""
            raise argparse.ArgumentTypeError(f"{text!r}: must be a {'whole' if whole else 'finite'} number {' and '.join(filter(None, (lo, hi)))}")
        return value
    parse.__name__ = "number"
    return parse


_SPEED = _number(high=MAX_SPEED_KMH, above=0.0)
_STATION = _number(-MAX_STATION_M, MAX_STATION_M)
_SCALE = _number(*SCALE_RANGE)


def _check_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="aligncheck", description="Check the vertical alignment of road designs "
                                "(LandXML, CSV, DXF, .zdm, IFC) against JTG D20-2017 or the scenic-road ruleset. "
                                "Other commands: aligncheck simulate|derive|calibrate|rulesets|vehicles|rules --help")
    p.add_argument("paths", nargs="*", metavar="PATH", help="files or folders (walked for .xml .csv .dxf .zdm .ifc)")
    p.add_argument("--ruleset", default="scenic", help="scenic, jtg or a ruleset .toml file (default scenic)")
    p.add_argument("--design-speed", type=_SPEED, metavar="KMH", help="design (JTG) or operating (scenic) speed")
    p.add_argument("--vehicle", metavar="NAME|FILE", help="vehicle to simulate (default: the ruleset's, if any)")
    p.add_argument("--no-simulation", action="store_true", help="skip the climb simulation (IVL/MVL rules)")
    p.add_argument("--alignment", metavar="NAME", help="check only this alignment")
    p.add_argument("--out", metavar="REPORT.xlsx", help="also write the Excel workbook")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.add_argument("--lang", choices=("zh", "en"), default="en", help="language of the text output and the workbook (default en)")
    p.add_argument("--units", choices=("m", "ft", "usft"), help="length unit of CSV tables (they cannot say)")
    p.add_argument("--reconstruction", action="store_true", help="apply the +1 %% reconstruction allowance (JTG, "
                   "40/30/20 km/h)")
    p.add_argument("--justified-grade", action="store_true", help="apply JTG's +1 %% for expressways at "
                   "120/100/80 km/h after technical-economic justification")
    p.add_argument("--road-class", type=int, choices=(1, 2, 3, 4), help="JTG road class (class-4 altitude "
                   "limit; the average-grade rule applies to classes 2-4)")
    p.add_argument("--detail-sheets", type=_number(0, whole=True), default=50, metavar="N",
                   help="profiles with detail (grades table, profile and speed charts) at most (default 50)")
    p.add_argument("--jobs", type=_number(0, MAX_JOBS, whole=True), default=0, metavar="N",
                   help="parallel processes (default: CPU count)")
    p.add_argument("--manifest", metavar="FILE", help="CSV with path, design speed, ruleset, alignment columns")
    _dxf_options(p)
    q = p.add_mutually_exclusive_group()
    q.add_argument("-q", "--quiet", action="store_true", help="no progress or summary on stderr")
    q.add_argument("-v", "--verbose", action="store_true", help="issues and notes; tracebacks of internal errors")
    p.add_argument("--version", action="version", version=f"aligncheck {__version__}")
    return p


def _dxf_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("DXF")
    g.add_argument("--dxf-layer", metavar="NAME")
    g.add_argument("--dxf-mode", choices=("auto", "profile", "3d"), default="auto")
    g.add_argument("--dxf-origin", metavar="X,Y")
    g.add_argument("--dxf-station0", type=_STATION, metavar="M")
    g.add_argument("--dxf-datum", type=_STATION, metavar="M")
    g.add_argument("--dxf-hscale", type=_SCALE, metavar="F")
    g.add_argument("--dxf-vscale", type=_SCALE, metavar="F")


def _reader_options(args) -> dict:
    opts = {}
    if getattr(args, "units", None):
        opts["units"] = args.units
    for key in ("dxf_layer", "dxf_mode", "dxf_station0", "dxf_datum", "dxf_hscale", "dxf_vscale"):
        val = getattr(args, key, None)
        if val is not None:
            opts[key] = val
    origin = getattr(args, "dxf_origin", None)
    if origin:
        try:
            x, y = (_STATION(t) for t in origin.split(","))
        except (ValueError, argparse.ArgumentTypeError):
            raise UsageError(f"--dxf-origin must be X,Y (finite, within ±{MAX_STATION_M:g}), not {origin!r}") from None
        opts["dxf_origin"] = (x, y)
    return opts


def collect(paths: list[str], refused: dict[str, str] | None = None) -> tuple[list[str], int]:
    """Files to check, in a stable order, and how many other files a folder walk skipped
    (``api.collect``: unreadable folders and symlinks out of the folder go to ``refused``)."""
    from .api import collect as api_collect

    return api_collect(paths, refused)


def _err(msg: str) -> None:
    """A line for people on stderr, control characters and non-UTF-8 bytes escaped."""
    from .writers.text import safe

    try:
        print(safe(msg), file=sys.stderr, flush=True)
    except (OSError, ValueError, AttributeError):
        pass  # stderr closed: nowhere left to say it


class _Terminated(KeyboardInterrupt):
    """SIGTERM (or SIGHUP), raised like Ctrl-C so the batch ends the same way: workers
    ended, nothing written."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def _on_signal(signum, frame) -> None:
    raise _Terminated(signum)


def _setup_process(argv: list[str]) -> dict:
    """Signals, output encodings and library log lines for a run of the command line; the
    signal handlers it replaced are returned (:func:`main` puts them back)."""
    import signal

    # A file-size limit (ulimit -f) makes writes fail with EFBIG instead of killing us;
    # SIGTERM and SIGHUP end a batch like Ctrl-C.
    wanted = {"SIGXFSZ": signal.SIG_IGN, "SIGTERM": _on_signal, "SIGHUP": _on_signal}
    old = {}
    for name, handler in wanted.items():
        if hasattr(signal, name):
            try:
                old[getattr(signal, name)] = signal.signal(getattr(signal, name), handler)
            except ValueError:  # not the main thread (an embedding program): leave its signals
                pass
    for stream in (sys.stdout, sys.stderr):
        try:  # a terminal that cannot show a character gets an escape, never an exception
            stream.reconfigure(errors="backslashreplace")
        except (AttributeError, ValueError, OSError):
            pass
    _route_library_logs(quiet=bool({"-q", "--quiet"} & set(argv)), verbose=bool({"-v", "--verbose"} & set(argv)))
    return old


class _LibraryLog:
    """Library log lines (ezdxf's, openpyxl's) through -q/-v: none under -q, errors by default
    (a reader reports what the library repaired as issues already), warnings too under -v
    (ezdxf's notes are dozens a drawing); each as one escaped line (their text can carry a
    drawing's control bytes)."""

    handler = None

    @classmethod
    def install(cls, level: int | None) -> None:
        import logging

        class Handler(logging.Handler):
            def emit(self, record):
                try:
                    _err(f"aligncheck: {record.name}: {record.levelname.lower()}: {record.getMessage()}")
                except Exception:
                    pass
        root = logging.getLogger()
        if cls.handler is None:
            cls.handler = Handler()
            root.addHandler(cls.handler)
        cls.handler.setLevel(logging.CRITICAL + 1 if level is None else level)
        for name in ("ezdxf", "openpyxl"):
            logging.getLogger(name).setLevel(logging.CRITICAL + 1 if level is None else level)


def _route_library_logs(quiet: bool, verbose: bool) -> None:
    import logging

    _LibraryLog.install(None if quiet else (logging.WARNING if verbose else logging.ERROR))


def main(argv: list[str] | None = None) -> int:
    import signal

    argv = list(sys.argv[1:] if argv is None else argv)
    old_handlers: dict = {}
    try:
        old_handlers = _setup_process(argv)
        if argv and argv[0] in SUBCOMMANDS:
            return {"simulate": cmd_simulate, "derive": cmd_derive, "calibrate": cmd_calibrate, "rulesets": cmd_rulesets,
                    "vehicles": cmd_vehicles, "rules": cmd_rules}[argv[0]](argv[1:])
        return cmd_check(argv)
    except SystemExit as exc:  # argparse: --help (0) or a usage error (2)
        return int(exc.code or 0) if isinstance(exc.code, int) else 2
    except AlignCheckError as exc:  # input, ruleset/vehicle or usage: the message, exit 2
        _err(f"aligncheck: {'ruleset/vehicle error: ' if isinstance(exc, ConfigError) else ''}{exc}")
        return 2
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM/SIGHUP (_Terminated)
        signum = getattr(exc, "signum", None)
        _err("aligncheck: " + (f"terminated by signal {signum}" if signum else "interrupted") + "; nothing written")
        return 128 + signum if signum else 130
    except Exception as exc:  # an OSError of ours (a ruleset, the output) or a bug: exit 2, one line
        return _failure(exc, verbose=bool({"-v", "--verbose"} & set(argv)))
    finally:
        for signum, handler in old_handlers.items():
            signal.signal(signum, handler)


def _failure(exc: Exception, verbose: bool) -> int:
    """One line for an exception no one else handled (exit 1 means only an error-level
    finding): an OSError names the file; anything else is an internal error, its traceback
    shown under -v."""
    if isinstance(exc, OSError):
        where = f" {exc.filename}" if exc.filename else ""
        _err(f"aligncheck: cannot read or write{where}: {exc.strerror or exc}")
        return 2
    if verbose:
        import traceback

        _err(traceback.format_exc().rstrip())
    _err(f"aligncheck: internal error ({type(exc).__name__}: {str(exc)[:200]})"
         + ("" if verbose else "; -v shows the traceback"))
    return 2


def entry() -> None:
    code = main()
    try:
        sys.stdout.flush()
    except (OSError, ValueError, AttributeError):
        code = code or 2
    _quiet_exit(code)


def _quiet_exit(code: int) -> None:
    """Exit without the interpreter's own flush of a stdout that is gone (it would print
    "Exception ignored ..." and change the exit code)."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass
    sys.exit(code)


def _check_out(out: str | None, inputs: list[str]) -> None:
    """Refuse an ``--out`` that cannot be written, or that names an input (a manifest too),
    before any file is checked: a batch is never run for a report that cannot be saved."""
    import tempfile

    if not out:
        return
    target = os.path.abspath(out)
    folder = os.path.dirname(target)
    if not os.path.isdir(folder):
        raise UsageError(f"--out {out}: folder {folder} does not exist")
    if os.path.isdir(target):
        raise UsageError(f"--out {out} is a folder")
    if os.path.exists(target):
        for p in inputs:
            try:
                same = os.path.exists(p) and os.path.samefile(p, target)
            except (OSError, ValueError):
                same = False
            if same:
                raise UsageError(f"--out {out} names an input file; inputs are never overwritten")
        if not os.path.isfile(target):
            raise UsageError(f"--out {out} exists and is not a regular file")
    if not out.lower().endswith(".xlsx"):
        raise UsageError(f"--out {out}: the workbook must end in .xlsx")
    try:  # the report is written beside the target and renamed: that must be possible
        fd, probe = tempfile.mkstemp(prefix=".aligncheck-probe-", dir=folder)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise UsageError(f"--out {out}: cannot write in {folder} ({exc.strerror or exc})") from None


class _Output:
    """stdout for the report: the first failed write (closed pipe, full disk, closed stdout)
    is kept, not raised, so the workbook is still written; the run then ends with exit 2 and
    one line saying so."""

    def __init__(self):
        self.error: str | None = None

    def _fail(self, exc: BaseException | None) -> None:
        if self.error is None:
            if isinstance(exc, BrokenPipeError):
                self.error = "stdout was closed by its reader (broken pipe): output cut short"
            elif exc is None:
                self.error = "stdout is closed: nothing printed"
            else:
                self.error = f"cannot write to stdout ({getattr(exc, 'strerror', None) or exc})"

    def lines(self, lines) -> None:
        if self.error is not None:
            return
        if sys.stdout is None:
            return self._fail(None)
        try:
            write = sys.stdout.write
            for line in lines:
                write(line + "\n")
            sys.stdout.flush()
        except (OSError, ValueError) as exc:
            self._fail(exc)

    def data(self, data: bytes) -> None:
        """A line of UTF-8 output (the JSON report) as it is, whatever stdout's text encoding."""
        if self.error is not None:
            return
        if sys.stdout is None:
            return self._fail(None)
        try:
            sys.stdout.flush()
            out = getattr(sys.stdout, "buffer", None)
            if out is None:
                sys.stdout.write(data.decode("utf-8") + "\n")
                sys.stdout.flush()
                return
            out.write(data + b"\n")
            out.flush()
        except (OSError, ValueError) as exc:
            self._fail(exc)


def _write_workbook(report, out: str, **kwargs) -> None:
    """The workbook, or a one-line UsageError (full disk, file-size limit, folder gone)."""
    from .writers import excel

    try:
        excel.write(report, out, **kwargs)
    except OSError as exc:
        raise UsageError(f"cannot write the workbook {out}: {exc.strerror or exc}; "
                         "any earlier report there is left as it was") from None


def cmd_check(argv: list[str]) -> int:
    from . import api

    args = _check_parser().parse_args(argv)
    # The API's engine: the same preparation and batch run as alignment_check.check().
    args.command_line = ["aligncheck", *argv]  # for the workbook's cover
    if args.manifest:
        _check_out(args.out, [args.manifest])  # --out naming the manifest: refused before it is read
    plan = api.prepare(args.paths, args.ruleset, args.design_speed, args.vehicle, alignment=args.alignment,
                       simulation=not args.no_simulation, reconstruction=args.reconstruction, justified=args.justified_grade,
                       road_class=args.road_class, manifest=args.manifest, reader_options=_reader_options(args),
                       verbose=args.verbose)
    _check_out(args.out, list(plan.files) + [args.manifest] * bool(args.manifest))
    meanwhile = None
    if args.out:
        from .writers import excel
        meanwhile = excel.preload
    report = api.run(plan, jobs=args.jobs, progress=None if args.quiet else _progress,
                     encode_json=args.format == "json", render_sheets=bool(args.out),
                     detail_sheets=args.detail_sheets if args.out else 0, meanwhile=meanwhile, lang=args.lang)
    return _emit(report, args)


def _manifest(args):
    """The manifest's rows (None without --manifest); an --out naming it refused first."""
    if not args.manifest:
        return None
    from .batch import read_manifest

    _check_out(args.out, [args.manifest])
    return read_manifest(args.manifest)


def _progress(done: int, total: int, failed: int, started: float) -> None:
    try:
        _show_progress(done, total, failed, started)
    except (OSError, ValueError, AttributeError):
        pass  # stderr closed: the batch goes on without progress


def _show_progress(done: int, total: int, failed: int, started: float) -> None:
    elapsed = time.monotonic() - started
    eta = elapsed / done * (total - done) if done else 0.0
    line = f"aligncheck: {done}/{total} files, {failed} failed, ETA {eta:.0f} s"
    if sys.stderr.isatty():
        width = 30
        filled = int(width * done / total) if total else width
        print(f"\r[{'#' * filled}{'.' * (width - filled)}] {line}", end="" if done < total else "\n",
              file=sys.stderr, flush=True)
    else:
        print(line, file=sys.stderr, flush=True)


def _emit(report, args) -> int:
    from .writers import text

    out = _Output()
    if args.format == "json":
        from .writers import json as json_writer
        out.data(json_writer.render(report))
        if not args.quiet:
            _err(text.summary_line(report, args.lang))
    else:
        out.lines(text.render(report, verbose=args.verbose, lang=args.lang))
    if args.out:
        _write_workbook(report, args.out, lang=args.lang, detail_sheets=getattr(args, "detail_sheets", 50),
                        command=getattr(args, "command_line", None))
        if not args.quiet:
            _err(f"aligncheck: workbook written to {args.out}")
    if out.error:
        _err(f"aligncheck: {out.error}")
        return 2
    return report.exit_code()


def cmd_simulate(argv: list[str]) -> int:
    from . import api

    p = argparse.ArgumentParser(prog="aligncheck simulate", description="Simulate the vehicle along a profile")
    p.add_argument("path", metavar="PATH")
    p.add_argument("--vehicle", required=True, metavar="NAME|FILE")
    p.add_argument("--speed", required=True, type=_SPEED, metavar="KMH", help="operating (entry) speed")
    p.add_argument("--direction", choices=("forward", "reverse", "both"), default="both")
    p.add_argument("--ruleset", default="scenic", help="ruleset for the IVL/MVL findings (default scenic)")
    p.add_argument("--alignment", metavar="NAME")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.add_argument("--out", metavar="REPORT.xlsx")
    p.add_argument("--lang", choices=("zh", "en"), default="en")
    p.add_argument("--units", choices=("m", "ft", "usft"))
    _dxf_options(p)
    q = p.add_mutually_exclusive_group()
    q.add_argument("-q", "--quiet", action="store_true")
    q.add_argument("-v", "--verbose", action="store_true")
    args = p.parse_args(argv)
    command = ["aligncheck", "simulate", *argv]
    plan = api.simulation_plan(args.path, args.vehicle, args.speed, args.direction, ruleset=args.ruleset,
                               alignment=args.alignment, reader_options=_reader_options(args), verbose=args.verbose)
    vehicle = plan.options.vehicle
    _check_out(args.out, [args.path])
    report = api.run(plan, jobs=1)
    out = _Output()
    if args.format == "json":
        from .writers import json as json_writer
        out.data(json_writer.render(report))
    else:
        from .writers.text import safe
        out.lines(safe(line) for line in _simulation_lines(report, vehicle, args.verbose, args.lang))
    if args.out:
        _write_workbook(report, args.out, lang=args.lang, command=command)
    if out.error:
        _err(f"aligncheck: {out.error}")
        return 2
    return _simulate_exit(report)


def _simulate_exit(report) -> int:
    """2 for an unreadable input; 1 for an error of a simulation rule (MVL: the vehicle cannot
    keep half its speed, the simulation fails; the other findings are not what `simulate` was
    asked about); else 0."""
    from . import rules

    if report.exit_code() == 2:
        return 2
    codes = rules.simulation_codes()
    return int(any(f.code in codes and f.severity == "error" for _, pr in report.profiles for f in pr.findings))


def _simulation_lines(report, vehicle, verbose: bool, lang: str = "en"):
    from . import rules
    from .rules import catalogue
    from .stations import format_k
    from .writers.text import where as text_where

    codes = rules.simulation_codes()
    for fr in report.files:
        if fr.status == "failed":
            yield f"{fr.path}: failed: {fr.error}"
        names = [p.alignment for p in fr.profiles]
        for pr in fr.profiles:
            where = text_where(fr, pr, names.count(pr.alignment) > 1)
            if pr.error:
                yield f"{where}: failed: {pr.error}"
            for t in pr.traces:
                at = t.station_m[t.speed_kmh.index(t.min_speed_kmh)]
                yield (f"{where}: {t.direction}: {vehicle.name} enters at {t.entry_speed_kmh:g} km/h, "
                       f"minimum {t.min_speed_kmh:.2f} km/h at {pr.display(at)}, largest loss {t.max_drop_kmh:.2f} km/h"
                       + (f", stalls at {format_k(t.stalled_at_m)}" if t.stalled_at_m is not None else ""))
                if verbose:
                    for x, v in zip(t.station_m, t.speed_kmh):
                        yield f"  {x:12.3f} {v:8.3f}"
            for f in pr.findings:
                if f.code in codes:
                    yield (f"{where}:{pr.display(f.start_m)}–{pr.display(f.end_m)}: {f.code} "
                           f"{catalogue.severity(f.severity, lang)}: {catalogue.message(f, lang)}")


def cmd_derive(argv: list[str]) -> int:
    from . import api
    from .derive import render_text, write_ruleset  # the module (see __init__)
    from .readers._common import ELEVATION_RANGE_M

    p = argparse.ArgumentParser(prog="aligncheck derive",
                                description="Derive MLS and LSL per speed for a vehicle (the paper's Table 3 method)")
    p.add_argument("--vehicle", required=True, metavar="NAME|FILE")
    p.add_argument("--speeds", default="60,50,40,30", metavar="60,50,40,30")
    p.add_argument("--ivl", type=_SPEED, default=None, metavar="KMH", help="ideal velocity loss (default: scenic's)")
    p.add_argument("--mvl-fraction", type=_number(above=0.0, high=1.0), default=None, metavar="F",
                   help="maximum velocity loss fraction (default: scenic's)")
    p.add_argument("--altitude", type=_number(*ELEVATION_RANGE_M), default=0.0, metavar="M",
                   help="elevation for the air density (default 0)")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.add_argument("--out", metavar="RULESET.toml", help="write a ruleset usable with --ruleset")
    args = p.parse_args(argv)
    try:
        speeds = [int(s) for s in args.speeds.split(",") if s.strip()]
    except ValueError:
        raise UsageError(f"--speeds must be whole km/h separated by commas, not {args.speeds!r}") from None
    if not speeds or any(not 0 < s <= MAX_SPEED_KMH for s in speeds):
        raise UsageError(f"--speeds needs speeds above 0 and at most {MAX_SPEED_KMH:g} km/h")
    if args.mvl_fraction is not None and not 0 < args.mvl_fraction < 1:
        raise UsageError("--mvl-fraction must be between 0 and 1")
    table = api.derive(args.vehicle, speeds, args.ivl, args.mvl_fraction, altitude_m=args.altitude)
    if args.out:
        if os.path.exists(args.out) and not args.out.lower().endswith(".toml"):
            raise UsageError(f"--out {args.out}: a ruleset file must end in .toml")
        write_ruleset(table, args.vehicle, args.out)
        _err(f"aligncheck: ruleset written to {args.out} (use it with --ruleset {args.out})")
    if args.format == "json":
        import json
        print(json.dumps(table, ensure_ascii=False, indent=1))
    else:
        for line in render_text(table):
            print(line)
    return 0


def _calibrate_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="aligncheck calibrate",
                                description="Fit vehicle parameters to measured speed logs along a road "
                                "(least squares of the simulated against the measured speeds)")
    p.add_argument("--vehicle", required=True, metavar="NAME|FILE", help="the vehicle to start from")
    p.add_argument("--profile", required=True, metavar="ROAD", help="the road the traces were driven on")
    p.add_argument("--alignment", metavar="NAME", help="the alignment, where the road file has several")
    p.add_argument("--trace", required=True, action="append", metavar="LOG.csv",
                   help="station (m) and speed (km/h) columns; one run one way; repeat for several")
    p.add_argument("--fit", required=True, metavar="PARAM[,PARAM...]", help="parameters to fit, e.g. power_kw,mass_factor")
    p.add_argument("--out", metavar="VEHICLE.toml", help="write the fitted vehicle file")
    p.add_argument("--name", metavar="NAME", help="the fitted vehicle's name (default: the base's + '-calibrated')")
    p.add_argument("--max-above", type=float, default=None, metavar="KMH",
                   help="how far a measured speed may rise above the trace's entry speed (noise; default 2)")
    p.add_argument("--units", choices=("m", "ft", "usft"), help="length unit of a CSV road (it cannot say)")
    p.add_argument("--format", choices=("text", "json"), default="text")
    _dxf_options(p)
    return p


def _road_profile(args):
    """The one profile of ``--profile`` (``--alignment`` picks) and its geometry."""
    from . import readers, segments

    profiles = readers.read(args.profile, **_reader_options(args)).profiles
    if args.alignment is not None:
        profiles = tuple(p for p in profiles if args.alignment in (p.alignment, f"{p.alignment}/{p.name}"))
    if len(profiles) != 1:
        names = ", ".join(f"{p.alignment}/{p.name}" for p in readers.read(args.profile, **_reader_options(args)).profiles)
        raise UsageError(f"--profile {args.profile}: {'no' if not profiles else len(profiles)} matching profiles; "
                         f"pick one with --alignment (the file has: {names or 'none'})")
    return profiles[0], segments.build(profiles[0])


def _check_toml_out(out: str | None, inputs: list[str]) -> None:
    if not out:
        return
    if not out.lower().endswith(".toml"):
        raise UsageError(f"--out {out}: a vehicle file must end in .toml")
    for src in inputs:
        if os.path.exists(src) and os.path.exists(out) and os.path.samefile(src, out):
            raise UsageError(f"--out {out} names an input file; inputs are never overwritten")


def cmd_calibrate(argv: list[str]) -> int:
    from . import calibrate, vehicles

    args = _calibrate_parser().parse_args(argv)
    base = vehicles.load(args.vehicle)
    names = [n.strip() for n in args.fit.split(",") if n.strip()]
    _check_toml_out(args.out, [args.profile, *args.trace])
    # A bad road or trace is an InputError naming the file and the row: main() prints it, exit 2.
    prof, geometry = _road_profile(args)
    traces = [calibrate.read_trace(t) for t in args.trace]
    above = calibrate.MAX_ABOVE_KMH if args.max_above is None else args.max_above
    cal = calibrate.fit(base, geometry.pieces, traces, names, above)
    name = args.name or f"{base.name}-calibrated"
    cal = cal.named(name)
    if args.out:
        calibrate.write_vehicle(cal, vehicles.sources(args.vehicle), name, args.out,
                                f"{args.profile} ({prof.alignment}/{prof.name})")
        _err(f"aligncheck: vehicle written to {args.out} (use it with --vehicle {args.out})")
    if args.format == "json":
        import json
        print(json.dumps(cal.as_dict(), ensure_ascii=False, indent=1))
    else:
        for line in calibrate.render_text(cal):
            print(line)
    return 0


def cmd_rulesets(argv: list[str]) -> int:
    from . import ruleset as rs_mod

    argparse.ArgumentParser(prog="aligncheck rulesets", description="List the bundled rulesets").parse_args(argv)
    for name, path in rs_mod.bundled("rulesets").items():
        rs = rs_mod.load(str(path))
        ext = f" (extends {rs.extends})" if rs.extends else ""
        print(f"{name}{ext}: {rs.title}")
        print(f"  speeds {', '.join(map(str, rs.speeds_kmh))} km/h, default {rs.default_speed_kmh}; "
              f"between rows: {rs.between_rows}; vehicle: {rs.vehicle or 'none'}")
        print(f"  source: {rs.source}")
        for code, rc in rs.rules.items():
            print(f"  {code:8s} {rc.params['severity']:8s} {rc.params['clause']}")
    return 0


def cmd_vehicles(argv: list[str]) -> int:
    from . import vehicles

    argparse.ArgumentParser(prog="aligncheck vehicles", description="List the bundled vehicles").parse_args(argv)
    for name, path in vehicles.available().items():
        v = vehicles.load(str(path))
        src = vehicles.sources(str(path))
        print(f"{name}: {v.title}")
        for key, value in v.params().items():
            if key == "name":
                continue
            print(f"  {key:20s} {value:<10g} {src[key]}")
    return 0


def cmd_rules(argv: list[str]) -> int:
    from . import rules
    from . import ruleset as rs_mod

    p = argparse.ArgumentParser(prog="aligncheck rules", description="List the rules: what each measures, how "
                                "its limit is looked up and compared; with --ruleset, every limit per speed")
    p.add_argument("--ruleset", metavar="NAME|FILE", help="also list this ruleset's values of every rule")
    args = p.parse_args(argv)
    rs = rs_mod.load(args.ruleset) if args.ruleset else None
    for line in rules.describe(rs):
        print(line)
    return 0


if __name__ == "__main__":  # pragma: no cover
    entry()
