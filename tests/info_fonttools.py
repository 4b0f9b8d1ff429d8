"""glyphscan info's tables against fontTools' reading of the same fonts.

Every font the test suite uses (the bundled ones, tests/data, and Debian's Inter, Noto Color Emoji,
WenQuanYi and the URW base 35 in OpenType and Type 1): each value `info --json` gives for head, hhea,
OS/2, post, the name table, the table directory, bitmap strikes, fvar's named instances, STAT and a Type 1
font's FontInfo must equal fontTools' own. Usage: info_fonttools.py GLYPHSCAN SOURCE_DIR
"""
import glob
import json
import os
import subprocess
import sys

from fontTools import t1Lib
from fontTools.ttLib import TTFont
from fontTools.ttLib.sfnt import calcChecksum

exe, source = sys.argv[1], sys.argv[2]
failures = []


def same(path, what, ours, theirs):
    if ours == theirs:
        return
    if isinstance(ours, dict) and isinstance(theirs, dict):  # only the fields that differ
        keys = sorted(set(ours) | set(theirs))
        ours = {k: ours.get(k) for k in keys if ours.get(k) != theirs.get(k)}
        theirs = {k: theirs.get(k) for k in keys if k in ours}
    failures.append(f"{path}: {what}: glyphscan {ours!r}, fontTools {theirs!r}")


def info(path, face=0):
    run = subprocess.run([exe, "info", "--font", path, "--face-index", str(face), "--json", "-"], capture_output=True, text=True)
    if run.returncode != 0:
        failures.append(f"{path}: info exited {run.returncode}: {run.stderr.strip()}")
        return None
    return json.loads(run.stdout)


def name_text(record):
    try:
        return record.toUnicode()
    except (UnicodeDecodeError, LookupError):
        return None


def check_sfnt(path, face):
    ours = info(path, face)
    if ours is None:
        return
    font = TTFont(path, fontNumber=face, lazy=True)
    where = f"{os.path.basename(path)}#{face}"

    head = font["head"]
    same(where, "head", ours["head"], {
        "font_revision": head.fontRevision, "flags": head.flags, "mac_style": head.macStyle, "units_per_em": head.unitsPerEm,
        "x_min": head.xMin, "y_min": head.yMin, "x_max": head.xMax, "y_max": head.yMax,
        "lowest_rec_ppem": head.lowestRecPPEM, "index_to_loc_format": head.indexToLocFormat})
    same(where, "metrics.units_per_em", ours["metrics"]["units_per_em"], head.unitsPerEm)
    if "hhea" in font:
        hhea = font["hhea"]
        same(where, "hhea", ours["hhea"], {
            "ascender": hhea.ascent, "descender": hhea.descent, "line_gap": hhea.lineGap,
            "advance_width_max": hhea.advanceWidthMax, "caret_slope_rise": hhea.caretSlopeRise,
            "caret_slope_run": hhea.caretSlopeRun, "number_of_hmetrics": hhea.numberOfHMetrics})
        if "glyf" not in font and "CFF " not in font and "CFF2" not in font:  # bitmap-only: metrics are the tables'
            same(where, "metrics (bitmap font)", [ours["metrics"][k] for k in ("ascender", "descender", "line_gap")],
                 [hhea.ascent, hhea.descent, hhea.lineGap])
            same(where, "bbox (bitmap font)", ours["metrics"]["bbox"], [head.xMin, head.yMin, head.xMax, head.yMax])
    if "OS/2" in font:
        os2 = font["OS/2"]
        p = os2.panose
        expected = {
            "version": os2.version, "x_avg_char_width": os2.xAvgCharWidth, "weight_class": os2.usWeightClass,
            "width_class": os2.usWidthClass, "fs_selection": os2.fsSelection, "vendor_id": os2.achVendID,
            "panose": [p.bFamilyType, p.bSerifStyle, p.bWeight, p.bProportion, p.bContrast, p.bStrokeVariation,
                       p.bArmStyle, p.bLetterForm, p.bMidline, p.bXHeight],
            "typo_ascender": os2.sTypoAscender, "typo_descender": os2.sTypoDescender, "typo_line_gap": os2.sTypoLineGap,
            "win_ascent": os2.usWinAscent, "win_descent": os2.usWinDescent,
            "x_height": os2.sxHeight if os2.version >= 2 else None,
            "cap_height": os2.sCapHeight if os2.version >= 2 else None}
        got = dict(ours["os2"])
        got.pop("fs_selection_flags")
        # fontTools drops the trailing NULs and spaces of achVendID; glyphscan keeps the four bytes as stored.
        got["vendor_id"] = got["vendor_id"].rstrip("\0 ")
        expected["vendor_id"] = expected["vendor_id"].rstrip("\0 ")
        same(where, "OS/2", got, expected)
    if "post" in font:
        post = font["post"]
        same(where, "post", ours["post"], {
            "format": post.formatType, "italic_angle": post.italicAngle, "underline_position": post.underlinePosition,
            "underline_thickness": post.underlineThickness, "is_fixed_pitch": post.isFixedPitch != 0})
        same(where, "metrics' underline", [ours["metrics"]["underline_position"], ours["metrics"]["underline_thickness"]],
             [post.underlinePosition, post.underlineThickness])

    expected_names = [{"name_id": n.nameID, "platform": n.platformID, "encoding": n.platEncID, "language": n.langID}
                      for n in font["name"].names]
    got_names = [{k: n[k] for k in ("name_id", "platform", "encoding", "language")} for n in ours["names"]]
    same(where, "name records", got_names, expected_names)
    for n, record in zip(ours["names"], font["name"].names):
        if n["text"] is not None:  # the encodings glyphscan decodes: each string as fontTools decodes it
            same(where, f"name {record.nameID} ({record.platformID}/{record.platEncID}/{record.langID})", n["text"], name_text(record))

    reader = font.reader
    expected_tables = []
    for tag, entry in reader.tables.items():
        data = bytearray(reader[tag])
        if tag == "head":
            data[8:12] = b"\0\0\0\0"
        expected_tables.append({"tag": tag, "checksum": entry.checkSum, "offset": entry.offset, "length": entry.length,
                                "checksum_ok": calcChecksum(bytes(data)) == entry.checkSum})
    same(where, "table directory", sorted(ours["tables"], key=lambda t: t["tag"]), sorted(expected_tables, key=lambda t: t["tag"]))

    ppems = []
    for tag in ("CBLC", "EBLC"):
        if tag in font:
            ppems += [s.bitmapSizeTable.ppemY for s in font[tag].strikes]
    if "sbix" in font:
        ppems += list(font["sbix"].strikes.keys())
    same(where, "strikes", sorted(s["y_ppem"] for s in ours["strikes"]), sorted(ppems))

    if "fvar" in font:
        names = font["name"]
        expected = []
        for inst in font["fvar"].instances:
            ps = inst.postscriptNameID
            expected.append({"name": names.getDebugName(inst.subfamilyNameID),
                             "postscript_name": names.getDebugName(ps) if ps not in (None, 0xFFFF) else "",
                             "coordinates": dict(inst.coordinates)})
        same(where, "named instances", ours["named_instances"], expected)
    if "STAT" in font:
        stat = font["STAT"].table
        names = font["name"]
        axes = [{"tag": a.AxisTag, "name_id": a.AxisNameID, "name": names.getDebugName(a.AxisNameID), "ordering": a.AxisOrdering}
                for a in (stat.DesignAxisRecord.Axis if stat.DesignAxisRecord else [])]
        values = []
        for v in (stat.AxisValueArray.AxisValue if stat.AxisValueArray else []):
            record = {"format": v.Format, "flags": v.Flags, "name_id": v.ValueNameID, "name": names.getDebugName(v.ValueNameID),
                      "nominal": None, "range_min": None, "range_max": None, "linked": None}
            if v.Format == 4:
                record["values"] = [{"axis_index": r.AxisIndex, "value": r.Value} for r in v.AxisValueRecord]
            elif v.Format == 2:
                record["values"] = [{"axis_index": v.AxisIndex, "value": v.NominalValue}]
                record.update(nominal=v.NominalValue, range_min=v.RangeMinValue, range_max=v.RangeMaxValue)
            else:
                record["values"] = [{"axis_index": v.AxisIndex, "value": v.Value}]
                if v.Format == 3:
                    record["linked"] = v.LinkedValue
            values.append(record)
        got = ours["stat"]
        same(where, "STAT version", (got["major_version"], got["minor_version"]), (font["STAT"].table.Version >> 16, font["STAT"].table.Version & 0xFFFF))
        same(where, "STAT axes", got["axes"], axes)
        same(where, "STAT values", got["values"], values)
        elided = getattr(stat, "ElidedFallbackNameID", None)
        same(where, "STAT elided fallback", got["elided_fallback_name_id"], elided)
    else:
        same(where, "STAT", ours["stat"], None)


def check_type1(path):
    ours = info(path)
    if ours is None:
        return
    font = t1Lib.T1Font(path)
    font.parse()
    fi = font["FontInfo"]
    same(os.path.basename(path), "Type 1 FontInfo", ours["type1"], {
        "version": fi.get("version", ""), "notice": fi.get("Notice", ""), "full_name": fi.get("FullName", ""),
        "family_name": fi.get("FamilyName", ""), "weight": fi.get("Weight", ""), "italic_angle": fi.get("ItalicAngle", 0),
        "is_fixed_pitch": bool(fi.get("isFixedPitch", False)), "underline_position": fi.get("UnderlinePosition", 0),
        "underline_thickness": fi.get("UnderlineThickness", 0)})
    same(os.path.basename(path), "tables of a Type 1 font", (ours["tables"], ours["head"], ours["os2"]), ([], None, None))


sfnt = sorted(glob.glob(os.path.join(source, "fonts", "*.[ot]tf")) + glob.glob(os.path.join(source, "tests", "data", "*.ttf")) +
              glob.glob("/usr/share/fonts/truetype/inter-vf/*.ttf") + glob.glob("/usr/share/fonts/opentype/urw-base35/*.otf") +
              ["/usr/share/fonts/truetype/noto/NotoColorEmoji.ttf"])
for path in sfnt:
    check_sfnt(path, 0)
for face in (0, 1):
    check_sfnt("/usr/share/fonts/truetype/wqy/wqy-microhei.ttc", face)
type1 = sorted(glob.glob("/usr/share/fonts/type1/urw-base35/*.t1"))
for path in type1:
    check_type1(path)

print(f"{len(sfnt) + 2} SFNT faces and {len(type1)} Type 1 fonts checked against fontTools")
for f in failures[:40]:
    print(f)
if failures:
    print(f"{len(failures)} differences")
    sys.exit(1)
