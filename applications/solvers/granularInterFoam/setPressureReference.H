// In a closed domain the pressure level is free: set p to pRefValue at the
// reference cell and keep p_rgh consistent with it
if (p_rgh.needReference())
{
    p += dimensionedScalar
    (
        "p",
        p.dimensions(),
        pRefValue - getRefCellValue(p, pRefCell)
    );
    p_rgh = p - rho*gh;
}
