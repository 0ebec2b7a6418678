"""cellfly.campaign: every method on seeded random instances, as `cellfly campaign`."""

from . import _cellfly

_LAYOUT_KEYS = ("radius", "width", "height", "isd", "jitter", "hole_probability")


def campaign(out, config=None, *, instances=None, stations=None, layout=None, seed=None,
             methods=None, method_options=None, threads=1, resume=False, **layout_options):
    """Runs a campaign into the folder `out` and returns its rows.

    The folder gets what `cellfly campaign --out` writes: campaign.json, results.csv (the same
    CSV) and summary.json. `config` is a campaign dict (the keys of campaign.json: instances,
    stations, seed, methods, layout, method_options); the keyword arguments override it:
    instances, stations (a list of L values), layout ("uniform" or "hex"), seed, methods,
    method_options (a dict), and the layout's radius, width, height, isd, jitter,
    hole_probability. threads=0: one per core. resume=True continues a stopped campaign.

    Returns one dict per row of results.csv, keys CAMPAIGN_COLUMNS (None for an empty cell), in
    the file's order: pandas.DataFrame(rows) takes it as is.
    """
    doc = dict(config or {})
    for key, value in (("instances", instances), ("stations", stations), ("seed", seed),
                       ("methods", methods), ("method_options", method_options)):
        if value is not None:
            doc[key] = list(value) if key in ("stations", "methods") else value
    unknown = sorted(set(layout_options) - set(_LAYOUT_KEYS))
    if unknown:
        raise TypeError("campaign() got unknown keyword arguments: " + ", ".join(unknown) +
                        " (layout keys: " + ", ".join(_LAYOUT_KEYS) + ")")
    if layout is not None or layout_options:
        doc["layout"] = dict(doc.get("layout") or {})
        if layout is not None:
            doc["layout"]["type"] = layout
        doc["layout"].update(layout_options)
    return _cellfly._run_campaign(doc, out, int(threads), bool(resume))
