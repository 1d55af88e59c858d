"""pandas conversions, used only where pandas is importable (never required)."""


def _pandas():
    try:
        import pandas
    except ImportError as error:
        raise ImportError("to_dataframe() needs pandas, which is not installed") from error
    return pandas


def to_dataframe(result):
    """A pandas DataFrame of a Simulation (columns t, phi1, ..., y3), of a dict of equal-length
    arrays (sweep(), crane.Manoeuvre.sample()) or of CriticalDistances."""
    pandas = _pandas()
    from ._liftdyn import DOFS, Simulation
    from ._vectorised import CriticalDistances

    if isinstance(result, Simulation):
        frame = pandas.DataFrame(result.q, columns=list(DOFS))
        frame.insert(0, "t", result.t)
        return frame
    if isinstance(result, CriticalDistances):
        return pandas.DataFrame({"a_cr": result.a_cr, "status": result.status_names(),
                                 "evaluations": result.evaluations})
    return pandas.DataFrame(dict(result))
