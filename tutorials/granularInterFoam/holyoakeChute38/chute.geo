// granularInterFoam: Holyoake & McElwaine 38 degree chute, gmsh geometry.
// A box L x W x (hIn + hAir) in the chute's frame (x down the chute, y across,
// z normal to the base), meshed with structured hexahedra by extrusion: the
// granular inflow layer (nzIn cells over hIn) and the air gap above it (nzAir
// cells over hAir) are two extrusions, so that the inflow patch is exactly
// the face below hIn. Allrun passes every parameter from system/caseSettings
// with -setnumber; the defaults below only let the file be opened in gmsh.
// Written as msh 2.2, the format v1912's gmshToFoam reads.

If (!Exists(L))     L = 3;       EndIf
If (!Exists(W))     W = 0.2;     EndIf
If (!Exists(hIn))   hIn = 0.03;  EndIf
If (!Exists(hAir))  hAir = 0.018; EndIf
If (!Exists(nx))    nx = 100;    EndIf
If (!Exists(ny))    ny = 16;     EndIf
If (!Exists(nzIn))  nzIn = 10;   EndIf
If (!Exists(nzAir)) nzAir = 6;   EndIf

Mesh.MshFileVersion = 2.2;

Point(1) = {0, 0, 0};
line[] = Extrude {L, 0, 0} { Point{1}; Layers{nx}; };
base[] = Extrude {0, W, 0} { Curve{line[1]}; Layers{ny}; Recombine; };
grains[] = Extrude {0, 0, hIn} { Surface{base[1]}; Layers{nzIn}; Recombine; };
air[] = Extrude {0, 0, hAir} { Surface{grains[0]}; Layers{nzAir}; Recombine; };

// Patches, found by position (tolerance e relative to the smallest length)
H = hIn + hAir;
e = 1e-6*W;
bottom[]   = Surface In BoundingBox {-e, -e, -e,      L + e, W + e, e};
top[]      = Surface In BoundingBox {-e, -e, H - e,   L + e, W + e, H + e};
inflow[]   = Surface In BoundingBox {-e, -e, -e,      e, W + e, hIn + e};
inAir[]    = Surface In BoundingBox {-e, -e, hIn - e, e, W + e, H + e};
outflow[]  = Surface In BoundingBox {L - e, -e, -e,   L + e, W + e, H + e};
right[]    = Surface In BoundingBox {-e, -e, -e,      L + e, e, H + e};
left[]     = Surface In BoundingBox {-e, W - e, -e,   L + e, W + e, H + e};

Physical Surface("base") = {bottom[]};
Physical Surface("inlet") = {inflow[]};
Physical Surface("atmosphere") = {top[], inAir[]};
Physical Surface("outlet") = {outflow[]};
Physical Surface("sideWalls") = {right[], left[]};
Physical Volume("chute") = {grains[1], air[1]};
