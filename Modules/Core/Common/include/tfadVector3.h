#ifndef tfadVector3_h
#define tfadVector3_h

#include <array>
#include <cmath>

namespace tfad
{
/** Three doubles in physical space (millimetres, DICOM patient LPS axes).
 *  A type of our own, so that its operators are found from any namespace. */
struct Vector3 : std::array<double, 3>
{};

inline Vector3 operator+(const Vector3 & a, const Vector3 & b) { return { a[0] + b[0], a[1] + b[1], a[2] + b[2] }; }
inline Vector3 operator-(const Vector3 & a, const Vector3 & b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
inline Vector3 operator*(double s, const Vector3 & a) { return { s * a[0], s * a[1], s * a[2] }; }
inline double  Dot(const Vector3 & a, const Vector3 & b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vector3 Cross(const Vector3 & a, const Vector3 & b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double  Norm(const Vector3 & a) { return std::sqrt(Dot(a, a)); }
inline Vector3 Normalized(const Vector3 & a) { return (1.0 / Norm(a)) * a; }

} // namespace tfad

#endif
