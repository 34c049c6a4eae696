"""``havmj iso10819 | exposure``: ISO 10819 glove transmissibility and ISO 5349 daily exposure from
the model (model-based estimates, not certifications)."""

from __future__ import annotations

import argparse
import sys

from analytics.iso import (
    EXTRAPOLATION_CAVEAT,
    MODEL_CAVEAT,
    builtin_tools,
    glove_iso10819,
    tool_exposure,
)
from havmj import outputs
from havmj.cli import common

ISO10819_DESCRIPTION = f"""\
ISO 10819 glove transmissibility from the model, in the 18 one-third-octave bands 25-1250 Hz
(nominal labels; exact centres 10^(n/10) Hz, edges centre*10^(-+1/20)).
  TR        band rms of |Z_tp/Z_H| (-): the skin side of the palm glove over the handle, the
            laboratory's palm-adapter reading; the bare-hand correction is exactly 1 in the model
  TR_M      mean of the bands 25-200 Hz (10 bands); criterion TR_M <= 0.90
  TR_H      mean of the bands 200-1250 Hz (9 bands); criterion TR_H <= 0.60
  TR finger band rms of |Z_tf/Z_H| (-), not part of ISO 10819
  relative  the paper's relative transmissibility (gloved/bare, base-referenced) of palm and
            fingers (-), band rms in the same bands
{MODEL_CAVEAT}
{EXTRAPOLATION_CAVEAT}
JSON: {{"params", "bands_hz", "center_hz", "tr", "tr_m", "tr_h", "criteria", "passes",
"tr_finger", "relative": {{"palm", "finger"}}}}. CSV: one row per band, one header row.
"""

EXPOSURE_DESCRIPTION = f"""\
W_h-weighted acceleration (ISO 8041-1 W_h, ISO 5349-1 a_hw = sqrt(sum (W_i a_i)^2), m/s^2) of a
tool's one-third-octave spectrum, without and with the glove of --params (the model's band
transmissibility TR_i; below 25 Hz the model's own value), the weighted glove transmissibility
TR_w (-), the daily exposure A(8) = a_hv sqrt(H / 8 h) (m/s^2) and the hours to reach the EU
exposure action value (EAV, 2.5 m/s^2) and limit value (ELV, 5 m/s^2) of Directive 2002/44/EC.
havmj models one axis: a_hv is that axis's a_hw.
--tool is a built-in example ({", ".join(builtin_tools())}; illustrative shapes, not
measurements) or a CSV file with the header band_hz,accel_m_s2: nominal one-third-octave
centres 6.3-1250 Hz (any subset, each once), rms acceleration in m/s^2 on the model's axis.
{MODEL_CAVEAT}
{EXTRAPOLATION_CAVEAT}
JSON: {{"tool", "hours", "tr_w", "a_hw", "a8", "hours_to_eav", "hours_to_elv"}}, the last four
as {{"without_glove", "with_glove"}}.
"""


def register(sub) -> None:
    p = sub.add_parser(
        "iso10819",
        help="ISO 10819 glove transmissibility TR_M, TR_H and verdict from the model (model-based estimate)",
        description=ISO10819_DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.set_defaults(run=run_iso10819)
    common.add_params(p)
    common.add_output(p, ("table", "json", "csv"))

    p = sub.add_parser(
        "exposure",
        help="W_h-weighted acceleration (m/s^2), A(8) and hours to the EU action/limit values, "
        "without and with the glove (model-based estimate)",
        description=EXPOSURE_DESCRIPTION,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.set_defaults(run=run_exposure)
    p.add_argument(
        "--tool", required=True, metavar="FILE|NAME", help="tool spectrum: a built-in name or a CSV file"
    )
    p.add_argument("--hours", required=True, metavar="H", help="daily exposure time in hours (> 0, <= 24)")
    common.add_params(p)
    common.add_output(p, ("table", "json"))


def _check_output(args: argparse.Namespace) -> None:
    if args.output is not None:
        outputs.check_target(args.output, "-o")


def run_iso10819(args: argparse.Namespace) -> int:
    _check_output(args)
    result = glove_iso10819(args.params)
    if args.format == "table":
        common.emit(result.to_table(), args.output)
        return 0
    text = common.to_json(result.to_dict()) if args.format == "json" else result.to_csv()
    common.emit(text, args.output)
    print(f"{result.verdict()}. {MODEL_CAVEAT} {EXTRAPOLATION_CAVEAT}", file=sys.stderr)
    return 0


def run_exposure(args: argparse.Namespace) -> int:
    _check_output(args)
    result = tool_exposure(args.tool, args.hours, args.params)
    if args.format == "table":
        common.emit(result.to_table(), args.output)
        return 0
    common.emit(common.to_json(result.to_dict()), args.output)
    print(MODEL_CAVEAT, file=sys.stderr)
    return 0
