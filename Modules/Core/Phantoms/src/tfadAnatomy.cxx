// The three phantoms standing in for the paper's data sets. Values are typical contrast-enhanced
// CT in HU; sizes in millimetres; axes LPS (x to the patient's left, y to the back, z to the head).
#include "tfadPhantom.h"
#include "tfadRandom.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tfad
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

namespace HU
{
constexpr float Air = -1000, Lung = -860, Fat = -100, VisceralFat = -80, Water = 0, Muscle = 50, Liver = 105,
                Spleen = 115, KidneyCortex = 180, KidneyMedulla = 70, Disc = 90, Trabecular = 230, Cortical = 900,
                Marrow = 300, ArterialContrast = 330, VenousContrast = 160, Myocardium = 75, Calcium = 950, Gas = -950;
}

/** A tube along a polyline: one capsule per segment. */
void
AddTube(Phantom & phantom, const std::vector<glm::dvec3> & points, double radius, float hu)
{
  for (std::size_t n = 0; n + 1 < points.size(); ++n)
  {
    phantom.Add(MakeCapsule(points[n], points[n + 1], radius), hu);
  }
}

/** A rib: cortical tube with marrow inside, along an elliptic arc that drops towards the front. */
void
AddRib(Phantom & phantom, double side, double z, double rx, double ry, double drop, double radius)
{
  std::vector<glm::dvec3> points;
  constexpr int        segments = 10;
  for (int n = 0; n <= segments; ++n)
  {
    // From beside the spine (behind, +y) round the flank to the front (-y).
    const double angle = kPi * (0.42 - 0.72 * n / double(segments));
    points.push_back({ side * rx * std::cos(angle), ry * std::sin(angle), z - drop * n / double(segments) });
  }
  AddTube(phantom, points, radius, HU::Cortical);
  AddTube(phantom, points, 0.55 * radius, HU::Marrow);
}

/** Pairs of ribs from zTop down to zBottom, `period` apart. */
void
AddRibCage(Phantom & phantom, double zTop, double zBottom, double period, double rx, double ry, double drop)
{
  for (double z = zTop; z > zBottom; z -= period)
  {
    for (double side : { -1.0, 1.0 })
    {
      AddRib(phantom, side, z, rx, ry, drop, 5.0);
    }
  }
}

/** Lumbar/thoracic spine: discs, vertebral bodies with cortical shell, and posterior arches. */
void
AddSpine(Phantom & phantom, double y, double zLow, double zHigh, double rx, double ry, double period)
{
  phantom.Add(MakeEllipticCylinder(0, y, rx, ry, zLow, zHigh), HU::Disc);
  for (double z = zLow; z < zHigh; z += period)
  {
    const double top = std::min(z + period * 0.85, zHigh);
    phantom.Add(MakeEllipticCylinder(0, y, rx, ry, z, top), HU::Cortical);
    phantom.Add(MakeEllipticCylinder(0, y, rx - 2, ry - 2, z + 1.5, top - 1.5), HU::Trabecular);
    const double mid = 0.5 * (z + top);
    for (double side : { -1.0, 1.0 })
    {
      phantom.Add(MakeCapsule({ side * 0.55 * rx, y + ry, mid }, { side * 0.35 * rx, y + 2.2 * ry, mid }, 4.5),
                  HU::Cortical);
    }
    phantom.Add(MakeCapsule({ 0, y + 2.1 * ry, mid }, { 0, y + 3.0 * ry, mid - 0.25 * period }, 4.0), HU::Cortical);
  }
}

/** A branching vessel or airway tree grown from `start`, each branch thinner, kept inside `inside`. */
void
AddTree(Phantom & phantom, Random & random, const Shape & inside, const glm::dvec3 & start, const glm::dvec3 & direction,
        double radius, double length, int depth, float hu, float lumenHu = 0, double wall = 0)
{
  const glm::dvec3 end = start + length * direction;
  if (depth == 0 || radius < 0.6 || inside.SignedDistance(end) > 0)
  {
    return;
  }
  phantom.Add(MakeCapsule(start, end, radius), hu);
  if (wall > 0)
  {
    phantom.Add(MakeCapsule(start, end, radius - wall), lumenHu);
  }
  for (int child = 0; child < 2; ++child)
  {
    // Children leave 25-45 degrees off the parent axis, in a random plane.
    glm::dvec3 side = glm::normalize(glm::cross(direction, glm::dvec3{ random.Uniform(-1, 1), random.Uniform(-1, 1), random.Uniform(-1, 1) }));
    const double angle = random.Uniform(0.45, 0.8) * (child == 0 ? 1 : -1);
    const glm::dvec3 next = glm::normalize(std::cos(angle) * direction + std::sin(angle) * side);
    AddTree(phantom, random, inside, end, next, radius * random.Uniform(0.68, 0.8), length * random.Uniform(0.7, 0.85),
            depth - 1, hu, lumenHu, wall);
  }
}

/** A path on the surface of an ellipsoid, for coronary arteries: (azimuth, height) pairs in degrees and mm. */
std::vector<glm::dvec3>
SurfacePath(const glm::dvec3 & centre, const glm::dvec3 & radii, const std::vector<std::pair<double, double>> & stations)
{
  std::vector<glm::dvec3> points;
  for (const auto & [azimuth, height] : stations)
  {
    const double h = std::clamp(height / radii[2], -0.95, 0.95);
    const double ring = std::sqrt(1 - h * h);
    const double a = azimuth * kPi / 180;
    points.push_back({ centre[0] + radii[0] * ring * std::cos(a), centre[1] + radii[1] * ring * std::sin(a),
                       centre[2] + height });
  }
  return points;
}
} // namespace

Phantom
MakeAbdomenPhantom(std::uint64_t seed)
{
  Phantom p;
  p.m_Name = "abdomen";
  p.m_DefaultSize = { 512, 512, 384 };
  p.m_FieldOfView = { 360, 360, 300 };
  const double zLow = -200, zHigh = 200; // beyond the field of view: the body leaves the volume top and bottom

  p.Add(MakeEllipticCylinder(0, 0, 165, 120, zLow, zHigh), HU::Fat);
  p.Add(MakeEllipticCylinder(0, 2, 150, 106, zLow, zHigh), HU::Muscle);
  p.Add(MakeEllipticCylinder(0, -2, 141, 96, zLow, zHigh), HU::VisceralFat);
  for (double side : { -1.0, 1.0 })
  {
    p.Add(MakeEllipticCylinder(side * 38, 78, 27, 22, zLow, zHigh), HU::Muscle); // paraspinal
    p.Add(MakeEllipticCylinder(side * 48, 50, 14, 20, zLow, 60), HU::Muscle);    // psoas
  }
  p.Add(MakeEllipsoid({ -55, -5, 70 }, { 88, 72, 95 }, -10), HU::Liver);
  p.Add(MakeEllipsoid({ -62, 10, 40 }, { 9, 9, 40 }, 0, 20), HU::VenousContrast); // portal vein in the liver
  p.Add(MakeEllipsoid({ 88, 38, 75 }, { 30, 48, 58 }, 30), HU::Spleen);
  for (double side : { -1.0, 1.0 })
  {
    const glm::dvec3 kidney{ side * 72, 48, -5 };
    p.Add(MakeEllipsoid(kidney, { 27, 32, 58 }, side * 25), HU::KidneyCortex);
    p.Add(MakeEllipsoid(kidney + glm::dvec3{ -side * 6, 0, 0 }, { 13, 17, 34 }, side * 25), HU::KidneyMedulla);
    p.Add(MakeCapsule({ 15, 22, 10 }, kidney + glm::dvec3{ -side * 18, 0, 5 }, 3.0), HU::ArterialContrast); // renal artery
  }
  p.Add(MakeEllipticCylinder(15, 22, 12, 12, zLow, zHigh), HU::ArterialContrast); // aorta
  p.Add(MakeEllipticCylinder(-24, 20, 13, 11, zLow, zHigh), HU::VenousContrast);  // inferior vena cava
  p.Add(MakeCapsule({ 15, 10, 30 }, { 15, -40, -20 }, 4.0), HU::ArterialContrast); // superior mesenteric artery

  // Bowel: loops of soft tissue in the lower front, with pockets of gas.
  Random random(seed ^ 0xA5D0Bull);
  for (int loop = 0; loop < 9; ++loop)
  {
    std::vector<glm::dvec3> path;
    glm::dvec3 point{ random.Uniform(-90, 90), random.Uniform(-80, -20), random.Uniform(-140, 10) };
    for (int n = 0; n < 6; ++n)
    {
      path.push_back(point);
      point = point + glm::dvec3{ random.Uniform(-25, 25), random.Uniform(-12, 12), random.Uniform(-20, 20) };
      point[1] = std::clamp(point[1], -85.0, -5.0);
    }
    AddTube(p, path, random.Uniform(9, 14), 35);
    const glm::dvec3 & gas = path[random.Next() % path.size()];
    p.Add(MakeEllipsoid(gas, { random.Uniform(5, 9), random.Uniform(4, 7), random.Uniform(5, 9) }), HU::Gas);
  }

  AddSpine(p, 55, zLow, zHigh, 22, 18, 36);
  AddRibCage(p, 150, 0, 36, 148, 104, 45);
  for (double side : { -1.0, 1.0 })
  {
    p.Add(MakeEllipsoid({ side * 95, 60, -150 }, { 28, 30, 45 }, side * 30), HU::Cortical); // iliac wings
    p.Add(MakeEllipsoid({ side * 95, 60, -150 }, { 23, 25, 40 }, side * 30), HU::Trabecular);
  }
  return p;
}

Phantom
MakeChestPhantom(std::uint64_t seed)
{
  Phantom p;
  p.m_Name = "chest";
  p.m_DefaultSize = { 512, 512, 512 };
  p.m_FieldOfView = { 360, 360, 360 };
  const double zLow = -220, zHigh = 220;

  p.Add(MakeEllipticCylinder(0, 0, 170, 125, zLow, zHigh), HU::Fat);
  p.Add(MakeEllipticCylinder(0, 1, 158, 114, zLow, zHigh), HU::Muscle);
  p.Add(MakeEllipticCylinder(0, 0, 148, 104, zLow, zHigh), 35); // mediastinum and chest wall soft tissue
  std::vector<std::unique_ptr<Shape>> lungs;
  for (double side : { -1.0, 1.0 })
  {
    lungs.push_back(MakeEllipsoid({ side * 74, 8, 20 }, { 60, 84, 150 }));
    p.Add(MakeEllipsoid({ side * 74, 8, 20 }, { 60, 84, 150 }), HU::Lung);
  }
  p.Add(MakeEllipsoid({ 22, -30, -75 }, { 62, 52, 58 }, 25), HU::Myocardium);
  p.Add(MakeEllipsoid({ 22, -30, -75 }, { 46, 38, 44 }, 25), HU::ArterialContrast - 80);
  AddTube(p, { { 5, -20, -40 }, { 2, -30, 30 }, { 12, -15, 75 }, { 25, 25, 80 }, { 25, 45, 40 } }, 14,
          HU::ArterialContrast - 80);                                                   // aortic arch
  p.Add(MakeEllipticCylinder(25, 45, 12, 12, zLow, 45), HU::ArterialContrast - 80);     // descending aorta
  p.Add(MakeCapsule({ -10, -30, -30 }, { 0, -5, 30 }, 12), HU::VenousContrast);          // pulmonary trunk

  // Airways: trachea down to the carina, then a bronchial tree into each lung.
  p.Add(MakeCapsule({ 0, -15, 230 }, { 0, -5, 55 }, 10), 40);
  p.Add(MakeCapsule({ 0, -15, 230 }, { 0, -5, 55 }, 8), HU::Air);
  Random random(seed ^ 0xC4E57ull);
  for (std::size_t n = 0; n < 2; ++n)
  {
    const double side = n == 0 ? -1.0 : 1.0;
    AddTree(p, random, *lungs[n], { 0, -5, 55 }, glm::normalize(glm::dvec3{ side, 0.2, -0.6 }), 7.0, 38, 6, 40, HU::Air, 1.5);
    // Pulmonary vessels: from the hilum outwards in several main directions.
    for (const glm::dvec3 & direction :
         { glm::dvec3{ side * 0.4, 0.2, 1.0 }, glm::dvec3{ side, 0.3, 0.9 }, glm::dvec3{ side, -0.2, -0.8 },
           glm::dvec3{ side * 0.4, 0.1, -1.0 }, glm::dvec3{ side, 0.8, -0.2 }, glm::dvec3{ side, -0.6, 0.2 } })
    {
      AddTree(p, random, *lungs[n], { side * 45, 0, 20 }, glm::normalize(direction), 5.5, 34, 9, 150);
    }
  }
  p.Add(MakeCapsule({ 0, -112, 120 }, { 0, -112, -70 }, 8), HU::Cortical); // sternum
  AddSpine(p, 60, zLow, zHigh, 18, 15, 28);
  AddRibCage(p, 190, -180, 30, 152, 108, 50);
  return p;
}

Phantom
MakeHeartPhantom(std::uint64_t seed)
{
  Phantom p;
  p.m_Name = "heart";
  p.m_DefaultSize = { 512, 448, 416 };
  p.m_FieldOfView = { 200, 175, 166 };
  const double zLow = -150, zHigh = 150;

  p.Add(MakeEllipticCylinder(0, 0, 170, 125, zLow, zHigh), 35);
  for (double side : { -1.0, 1.0 })
  {
    p.Add(MakeEllipsoid({ side * 100, 15, 0 }, { 55, 80, 200 }), HU::Lung);
  }
  const glm::dvec3 heart{ 0, 0, -5 };
  p.Add(MakeEllipsoid(heart, { 72, 60, 64 }, 30, 15), HU::Fat); // epicardial fat
  p.Add(MakeEllipsoid(heart + glm::dvec3{ 14, 6, -4 }, { 46, 38, 52 }, 30, 15), HU::Myocardium);     // left ventricle wall
  p.Add(MakeEllipsoid(heart + glm::dvec3{ 14, 6, -4 }, { 32, 25, 40 }, 30, 15), 420);                // left ventricle
  p.Add(MakeEllipsoid(heart + glm::dvec3{ -22, -20, -4 }, { 36, 27, 40 }, 30, 15), HU::Myocardium);  // right ventricle wall
  p.Add(MakeEllipsoid(heart + glm::dvec3{ -22, -20, -4 }, { 31, 22, 35 }, 30, 15), 300);             // right ventricle
  p.Add(MakeEllipsoid(heart + glm::dvec3{ 12, 38, 32 }, { 27, 20, 21 }), 400);                       // left atrium
  p.Add(MakeEllipsoid(heart + glm::dvec3{ -38, 8, 28 }, { 25, 22, 25 }), 290);                       // right atrium
  AddTube(p, { heart + glm::dvec3{ 5, 0, 30 }, heart + glm::dvec3{ 0, -12, 70 }, heart + glm::dvec3{ 10, 5, 110 } }, 14, 410);
  p.Add(MakeEllipticCylinder(30, 72, 12, 12, zLow, zHigh), 400);                          // descending aorta
  p.Add(MakeCapsule(heart + glm::dvec3{ -15, -35, 20 }, heart + glm::dvec3{ 5, -30, 80 }, 13), 300); // pulmonary trunk

  // Coronary arteries on the epicardial surface, tapering: the narrow features of this data set.
  const glm::dvec3 surface{ 66, 55, 58 };
  const std::vector<std::pair<double, double>> lad{ { -60, 40 }, { -80, 25 }, { -95, 5 }, { -105, -20 }, { -110, -45 } };
  const std::vector<std::pair<double, double>> lcx{ { -40, 40 }, { 0, 35 }, { 40, 25 }, { 75, 10 }, { 95, -10 } };
  const std::vector<std::pair<double, double>> rca{ { -130, 38 }, { -160, 25 }, { 170, 5 }, { 140, -15 }, { 115, -35 } };
  for (const auto * artery : { &lad, &lcx, &rca })
  {
    const std::vector<glm::dvec3> path = SurfacePath(heart, surface, *artery);
    for (std::size_t n = 0; n + 1 < path.size(); ++n)
    {
      p.Add(MakeCapsule(path[n], path[n + 1], 1.9 - 0.25 * double(n)), 420);
    }
  }
  Random random(seed ^ 0x4EA27ull);
  for (int plaque = 0; plaque < 4; ++plaque)
  {
    const auto & artery = plaque % 2 ? lad : rca;
    const std::vector<glm::dvec3> path = SurfacePath(heart, surface, artery);
    const std::size_t          n = random.Next() % (path.size() - 1);
    const double               t = random.Uniform(0.2, 0.8);
    p.Add(MakeEllipsoid(path[n] + t * (path[n + 1] - path[n]), { 1.6, 1.6, 1.6 }), HU::Calcium);
  }
  p.Add(MakeCapsule({ 0, -78, 80 }, { 0, -80, -80 }, 7), HU::Cortical); // sternum
  AddSpine(p, 88, zLow, zHigh, 18, 15, 28);
  return p;
}

} // namespace tfad
