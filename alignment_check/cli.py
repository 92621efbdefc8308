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

SUBCOMMANDS = ("simulate", "derive", "rulesets", "vehicles", "rules")


def _check_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="aligncheck", description="Check the vertical alignment of road designs "
                                "(LandXML, CSV, DXF, .zdm) against JTG D20-2017 or the scenic-road ruleset. "
                                "Other commands: aligncheck simulate|derive|rulesets|vehicles|rules --help")
    p.add_argument("paths", nargs="*", metavar="PATH", help="files or folders (walked for .xml .csv .dxf .zdm)")
    p.add_argument("--ruleset", default="scenic", help="scenic, jtg or a ruleset .toml file (default scenic)")
    p.add_argument("--design-speed", type=float, metavar="KMH", help="design (JTG) or operating (scenic) speed")
    p.add_argument("--vehicle", metavar="NAME|FILE", help="vehicle to simulate (default: the ruleset's, if any)")
    p.add_argument("--no-simulation", action="store_true", help="skip the climb simulation (IVL/MVL rules)")
    p.add_argument("--alignment", metavar="NAME", help="check only this alignment")
    p.add_argument("--out", metavar="REPORT.xlsx", help="also write the Excel workbook")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.add_argument("--lang", choices=("zh", "en"), default="en", help="language of the text output and the workbook (default en)")
    p.add_argument("--units", choices=("m", "ft", "usft"), help="length unit of CSV tables (they cannot say)")
    p.add_argument("--reconstruction", action="store_true", help="apply the +1 %% reconstruction allowance (JTG)")
    p.add_argument("--road-class", type=int, choices=(1, 2, 3, 4), help="JTG road class (class-4 altitude "
                   "limit; the average-grade rule applies to classes 2-4)")
    p.add_argument("--detail-sheets", type=int, default=50, metavar="N",
                   help="profiles with detail (grades table, profile and speed charts) at most (default 50)")
    p.add_argument("--jobs", type=int, default=0, metavar="N", help="parallel processes (default: CPU count)")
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
    g.add_argument("--dxf-station0", type=float, metavar="M")
    g.add_argument("--dxf-datum", type=float, metavar="M")
    g.add_argument("--dxf-hscale", type=float, metavar="F")
    g.add_argument("--dxf-vscale", type=float, metavar="F")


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
            x, y = (float(t) for t in origin.split(","))
        except ValueError:
            raise UsageError(f"--dxf-origin must be X,Y, not {origin!r}") from None
        opts["dxf_origin"] = (x, y)
    return opts


def collect(paths: list[str]) -> tuple[list[str], int]:
    """Files to check, in a stable order, and how many other files a folder walk skipped."""
    from .readers import WALKED_SUFFIXES

    files, skipped = [], 0
    for p in paths:
        if os.path.isdir(p):
            for root, dirs, names in os.walk(p):
                dirs.sort()
                for n in sorted(names):
                    if n.lower().endswith(WALKED_SUFFIXES):
                        files.append(os.path.join(root, n))
                    else:
                        skipped += 1
        else:
            files.append(p)
    return files, skipped


def _err(msg: str) -> None:
    print(msg, file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        if argv and argv[0] in SUBCOMMANDS:
            return {"simulate": cmd_simulate, "derive": cmd_derive, "rulesets": cmd_rulesets,
                    "vehicles": cmd_vehicles, "rules": cmd_rules}[argv[0]](argv[1:])
        return cmd_check(argv)
    except SystemExit as exc:  # argparse: --help (0) or a usage error (2)
        return int(exc.code or 0) if isinstance(exc.code, int) else 2
    except ConfigError as exc:
        _err(f"aligncheck: ruleset/vehicle error: {exc}")
        return 2
    except UsageError as exc:
        _err(f"aligncheck: {exc}")
        return 2
    except AlignCheckError as exc:
        _err(f"aligncheck: {exc}")
        return 2
    except KeyboardInterrupt:
        _err("aligncheck: interrupted; nothing written")
        return 130


def entry() -> None:
    sys.exit(main())


def _check_out(out: str | None, inputs: list[str]) -> None:
    if not out:
        return
    target = os.path.abspath(out)
    folder = os.path.dirname(target)
    if not os.path.isdir(folder):
        raise UsageError(f"--out {out}: folder {folder} does not exist")
    if os.path.isdir(target):
        raise UsageError(f"--out {out} is a folder")
    for p in inputs:
        if os.path.exists(p) and os.path.exists(target) and os.path.samefile(p, target):
            raise UsageError(f"--out {out} names an input file; inputs are never overwritten")
    if not out.lower().endswith(".xlsx"):
        raise UsageError(f"--out {out}: the workbook must end in .xlsx")


def cmd_check(argv: list[str]) -> int:
    from . import ruleset as rs_mod
    from . import vehicles
    from .batch import run_batch
    from .pipeline import Options

    args = _check_parser().parse_args(argv)
    args.command_line = ["aligncheck", *argv]  # for the workbook's cover
    rs = rs_mod.load(args.ruleset)
    if args.design_speed is not None and not rs.has_speed(args.design_speed):
        raise UsageError(f"--design-speed {args.design_speed:g} km/h is not in ruleset {rs.name!r}; it has "
                         f"{', '.join(str(s) for s in rs.speeds_kmh)} km/h (no interpolation between speeds)")
    vehicle = None
    if not args.no_simulation:
        name = args.vehicle or rs.vehicle
        vehicle = vehicles.load(name) if name else None
    opts = Options(design_speed_kmh=args.design_speed, alignment=args.alignment, vehicle=vehicle,
                   vehicle_requested=bool(args.vehicle), simulate=not args.no_simulation, reconstruction=args.reconstruction, road_class=args.road_class,
                   reader_options=_reader_options(args), verbose=args.verbose)
    if not args.paths and not args.manifest:
        raise UsageError("give at least one PATH or --manifest FILE (aligncheck --help)")
    files, skipped = collect(args.paths)
    manifest_rows = None
    if args.manifest:
        from .batch import read_manifest
        manifest_rows = read_manifest(args.manifest)
        files = [m.path for m in manifest_rows] + files
    if not files:
        raise UsageError("no input files found" + (f" ({skipped} other files skipped)" if skipped else ""))
    _check_out(args.out, files)
    meanwhile = None
    if args.out:
        from .writers import excel
        meanwhile = excel.preload
    report = run_batch(files, rs, opts, jobs=args.jobs, skipped=skipped, manifest=manifest_rows,
                       progress=None if args.quiet else _progress,
                       encode_json=args.format == "json", render_sheets=bool(args.out),
                       detail_sheets=args.detail_sheets if args.out else 0, meanwhile=meanwhile, lang=args.lang)
    return _emit(report, args)


def _progress(done: int, total: int, failed: int, started: float) -> None:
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


def _print_bytes(data: bytes) -> None:
    """A line of UTF-8 output (the JSON report) as it is, whatever stdout's text encoding."""
    sys.stdout.flush()
    out = getattr(sys.stdout, "buffer", None)
    if out is None:
        print(data.decode("utf-8"))
        return
    out.write(data + b"\n")
    out.flush()


def _emit(report, args) -> int:
    from .writers import text

    if args.format == "json":
        from .writers import json as json_writer
        _print_bytes(json_writer.render(report))
        if not args.quiet:
            _err(text.summary_line(report, args.lang))
    else:
        for line in text.render(report, verbose=args.verbose, lang=args.lang):
            print(line)
    if args.out:
        from .writers import excel
        excel.write(report, args.out, lang=args.lang, detail_sheets=getattr(args, "detail_sheets", 50),
                    command=getattr(args, "command_line", None))
        if not args.quiet:
            _err(f"aligncheck: workbook written to {args.out}")
    return report.exit_code()


def cmd_simulate(argv: list[str]) -> int:
    from . import ruleset as rs_mod
    from . import vehicles
    from .batch import run_batch
    from .pipeline import Options
    from .stations import format_k
    from .rules import catalogue
    from .writers.text import where as text_where

    p = argparse.ArgumentParser(prog="aligncheck simulate", description="Simulate the vehicle along a profile")
    p.add_argument("path", metavar="PATH")
    p.add_argument("--vehicle", required=True, metavar="NAME|FILE")
    p.add_argument("--speed", required=True, type=float, metavar="KMH", help="operating (entry) speed")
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
    if args.speed <= 0:
        raise UsageError("--speed must be positive")
    rs = rs_mod.load(args.ruleset)
    vehicle = vehicles.load(args.vehicle)
    dirs = ("forward", "reverse") if args.direction == "both" else (args.direction,)
    # The speed need not be tabulated for a simulation: the rules run only if it is.
    opts = Options(design_speed_kmh=args.speed, alignment=args.alignment, vehicle=vehicle, directions=dirs,
                   vehicle_requested=True,
                   reader_options=_reader_options(args), verbose=args.verbose)
    _check_out(args.out, [args.path])
    report = run_batch([args.path], rs, opts, jobs=1, progress=None)
    if args.format == "json":
        from .writers import json as json_writer
        _print_bytes(json_writer.render(report))
    else:
        for fr in report.files:
            if fr.status == "failed":
                print(f"{fr.path}: failed: {fr.error}")
            names = [p.alignment for p in fr.profiles]
            for pr in fr.profiles:
                where = text_where(fr, pr, names.count(pr.alignment) > 1)
                if pr.error:
                    print(f"{where}: failed: {pr.error}")
                for t in pr.traces:
                    at = t.station_m[t.speed_kmh.index(t.min_speed_kmh)]
                    print(f"{where}: {t.direction}: {vehicle.name} enters at {t.entry_speed_kmh:g} km/h, "
                          f"minimum {t.min_speed_kmh:.2f} km/h at {pr.display(at)}, largest loss {t.max_drop_kmh:.2f} km/h"
                          + (f", stalls at {format_k(t.stalled_at_m)}" if t.stalled_at_m is not None else ""))
                    if args.verbose:
                        for x, v in zip(t.station_m, t.speed_kmh):
                            print(f"  {x:12.3f} {v:8.3f}")
                for f in pr.findings:
                    if f.code in ("IVL", "MVL"):
                        print(f"{where}:{pr.display(f.start_m)}–{pr.display(f.end_m)}: {f.code} "
                              f"{catalogue.severity(f.severity, args.lang)}: {catalogue.message(f, args.lang)}")
    if args.out:
        from .writers import excel
        excel.write(report, args.out, lang=args.lang, command=command)
    return _simulate_exit(report)


def _simulate_exit(report) -> int:
    """2 for an unreadable input; 1 for an MVL error (the vehicle cannot keep half its speed: the
    simulation fails; the other findings are not what `simulate` was asked about); else 0."""
    if report.exit_code() == 2:
        return 2
    return int(any(f.code == "MVL" and f.severity == "error" for _, pr in report.profiles for f in pr.findings))


def cmd_derive(argv: list[str]) -> int:
    from . import derive, vehicles

    p = argparse.ArgumentParser(prog="aligncheck derive",
                                description="Derive MLS and LSL per speed for a vehicle (the paper's Table 3 method)")
    p.add_argument("--vehicle", required=True, metavar="NAME|FILE")
    p.add_argument("--speeds", default="60,50,40,30", metavar="60,50,40,30")
    p.add_argument("--ivl", type=float, default=None, metavar="KMH", help="ideal velocity loss (default: scenic's)")
    p.add_argument("--mvl-fraction", type=float, default=None, metavar="F", help="maximum velocity loss fraction (default: scenic's)")
    p.add_argument("--altitude", type=float, default=0.0, metavar="M", help="elevation for the air density (default 0)")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.add_argument("--out", metavar="RULESET.toml", help="write a ruleset usable with --ruleset")
    args = p.parse_args(argv)
    try:
        speeds = [int(s) for s in args.speeds.split(",") if s.strip()]
    except ValueError:
        raise UsageError(f"--speeds must be whole km/h separated by commas, not {args.speeds!r}") from None
    if not speeds or any(s <= 0 for s in speeds):
        raise UsageError("--speeds needs positive speeds")
    vehicle = vehicles.load(args.vehicle)
    ivl, mvl = derive.default_losses(args.ivl, args.mvl_fraction)
    if not 0 < mvl < 1:
        raise UsageError("--mvl-fraction must be between 0 and 1")
    table = derive.derive(vehicle, speeds, ivl, mvl, args.altitude)
    if args.out:
        if os.path.exists(args.out) and not args.out.lower().endswith(".toml"):
            raise UsageError(f"--out {args.out}: a ruleset file must end in .toml")
        derive.write_ruleset(table, args.vehicle, args.out)
        _err(f"aligncheck: ruleset written to {args.out} (use it with --ruleset {args.out})")
    if args.format == "json":
        import json
        print(json.dumps(table, ensure_ascii=False, indent=1))
    else:
        for line in derive.render_text(table):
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
    from .rules import load_all

    argparse.ArgumentParser(prog="aligncheck rules", description="List the rules").parse_args(argv)
    for code, spec in sorted(load_all().items()):
        params = ", ".join(f"{k} ({t})" for k, t in {**spec.params, **spec.optional}.items())
        print(f"{code:8s} [{spec.family}] {spec.summary}")
        print(f"         parameters: {params}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    entry()
