// No phase-change sources: the alpha equation of VoF is solved as it is
zeroField Su;
zeroField Sp;
zeroField divU;
