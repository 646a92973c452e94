#include "common/transport/fastdds/convert_contacts.hpp"

#include "common/transport/wire_support/member_count.hpp"
#include "common/transport/fastdds/wire_bounds.hpp"

namespace vfleet::transport::fastdds {
namespace {

// The contract this file converts: the shape of the messages, and the IDL bounds and enumerators
// that must equal messages.hpp's.
VFLEET_ASSERT_MEMBERS(msgs::Contact, 10);
VFLEET_ASSERT_MEMBERS(msgs::ContactList, 9);
VFLEET_ASSERT_WIRE_STRING(ContactList, source_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(ContactList, recipient_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(Contact, contact_id, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Contact, name, msgs::kMaxNameLength);
static_assert(static_cast<std::uint32_t>(msgs::ContactSource::kFleet) == wire::CONTACT_FLEET);
static_assert(msgs::kMaxContacts == wire::MAX_CONTACTS);
static_assert(msgs::kMaxNameLength == wire::MAX_NAME);

void PutContact(const msgs::Contact& in, wire::Contact& out, const FieldPath& path, Errors& errors) {
  PutString(in.contact_id, out.contact_id(), path.Field("contact_id"), errors);
  ConvertEnum(in.source, msgs::ContactSource::kFleet, out.source(), path.Field("source"), errors);
  PutString(in.name, out.name(), path.Field("name"), errors);
  out.x_m(in.x_m);
  out.y_m(in.y_m);
  out.course_rad(in.course_rad);
  out.speed_mps(in.speed_mps);
  out.radius_m(in.radius_m);
  out.seen_ns(in.seen_ns);
  out.stale(in.stale);
}

void GetContact(const wire::Contact& in, msgs::Contact& out, const FieldPath& path, Errors& errors) {
  out.contact_id = GetString(in.contact_id());
  ConvertEnum(in.source(), wire::CONTACT_FLEET, out.source, path.Field("source"), errors);
  out.name = GetString(in.name());
  out.x_m = in.x_m();
  out.y_m = in.y_m();
  out.course_rad = in.course_rad();
  out.speed_mps = in.speed_mps();
  out.radius_m = in.radius_m();
  out.seen_ns = in.seen_ns();
  out.stale = in.stale();
}

void PutList(const msgs::ContactList& in, wire::ContactList& out, const FieldPath& path, Errors& errors) {
  PutString(in.source_id, out.source_id(), path.Field("source_id"), errors);
  out.stamp_ns(in.stamp_ns);
  out.step(in.step);
  ConvertSequence(in.contacts, msgs::kMaxContacts, "contacts", out.contacts(), path.Field("contacts"), errors,
                  PutContact);
  out.page(in.page);
  out.pages(in.pages);
  out.overflow(in.overflow);
  PutString(in.recipient_id, out.recipient_id(), path.Field("recipient_id"), errors);
  out.range_m(in.range_m);
}

void GetList(const wire::ContactList& in, msgs::ContactList& out, const FieldPath& path, Errors& errors) {
  out.source_id = GetString(in.source_id());
  out.stamp_ns = in.stamp_ns();
  out.step = in.step();
  ConvertSequence(in.contacts(), msgs::kMaxContacts, "contacts", out.contacts, path.Field("contacts"), errors,
                  GetContact);
  out.page = in.page();
  out.pages = in.pages();
  out.overflow = in.overflow();
  out.recipient_id = GetString(in.recipient_id());
  out.range_m = in.range_m();
}

}  // namespace

Result<wire::ContactList> ToWire(const msgs::ContactList& in) {
  return ConvertMessage<wire::ContactList>(in, "ContactList", PutList);
}
Result<msgs::ContactList> FromWire(const wire::ContactList& in) {
  return ConvertMessage<msgs::ContactList>(in, "ContactList", GetList);
}

}  // namespace vfleet::transport::fastdds
