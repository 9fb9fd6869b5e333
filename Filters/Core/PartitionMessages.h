// SurfaceTracking core, private to Partition*.cxx: raw bytes in and out of the messages between
// the processes of a distributed run (plain data: Eigen's fixed-size vectors are plain arrays).
#ifndef SurfaceTracking_PartitionMessages_h
#define SurfaceTracking_PartitionMessages_h

#include <cstring>
#include <stdexcept>
#include <vector>

namespace surftrack
{
namespace messages
{
class Writer
{
public:
  explicit Writer(std::vector<char>& buffer)
    : Buffer(buffer)
  {
  }
  void Bytes(const void* data, std::size_t n)
  {
    const char* p = static_cast<const char*>(data);
    this->Buffer.insert(this->Buffer.end(), p, p + n);
  }
  template <typename T>
  void Put(const T& value)
  {
    this->Bytes(&value, sizeof(T)); // plain data (Eigen's fixed-size vectors are plain arrays)
  }
  template <typename T>
  void PutVector(const std::vector<T>& values)
  {
    this->Put(static_cast<long long>(values.size()));
    this->Bytes(values.data(), values.size() * sizeof(T));
  }

private:
  std::vector<char>& Buffer;
};

class Reader
{
public:
  explicit Reader(const std::vector<char>& buffer)
    : Buffer(buffer)
  {
  }
  void Bytes(void* data, std::size_t n)
  {
    if (this->Pos + n > this->Buffer.size())
    {
      throw std::runtime_error("Partition: a message is shorter than its contents");
    }
    if (n == 0)
    {
      return; // an empty vector's data() may be null, which memcpy must not get
    }
    std::memcpy(data, this->Buffer.data() + this->Pos, n);
    this->Pos += n;
  }
  template <typename T>
  T Get()
  {
    T value;
    this->Bytes(&value, sizeof(T));
    return value;
  }
  template <typename T>
  std::vector<T> GetVector()
  {
    std::vector<T> values(static_cast<std::size_t>(this->Get<long long>()));
    this->Bytes(values.data(), values.size() * sizeof(T));
    return values;
  }

private:
  const std::vector<char>& Buffer;
  std::size_t Pos = 0;
};
}
}

#endif
