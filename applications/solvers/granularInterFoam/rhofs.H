// Densities used by VoF's alpha equation for the mass flux rhoPhi
const dimensionedScalar& rho1f(rho1);
const dimensionedScalar& rho2f(rho2);
