#include "common/transport/cyclonedds/convert_contacts.hpp"

#include "common/transport/cyclonedds/wire_bounds.hpp"
#include "common/transport/wire_support/member_count.hpp"

namespace vfleet::transport::cyclonedds {
namespace {

// The contract this file converts: the shape of the messages, and the IDL bounds and enumerators
// that must equal messages.hpp's.
VFLEET_ASSERT_MEMBERS(msgs::Contact, 10);
VFLEET_ASSERT_MEMBERS(msgs::ContactList, 9);
VFLEET_ASSERT_WIRE_STRING(ContactList, source_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(ContactList, recipient_id, msgs::kMaxIdLength);
VFLEET_ASSERT_WIRE_STRING(Contact, contact_id, msgs::kMaxNameLength);
VFLEET_ASSERT_WIRE_STRING(Contact, name, msgs::kMaxNameLength);
static_assert(static_cast<std::uint32_t>(msgs::ContactSource::kFleet) == vfleet_wire_CONTACT_FLEET);
static_assert(msgs::kMaxContacts == vfleet_wire_MAX_CONTACTS);
static_assert(msgs::kMaxNameLength == vfleet_wire_MAX_NAME);

// The plain members, the same name and type on both sides: one list serves both directions.
template <typename From, typename To>
void CopyPlainContact(const From& in, To& out) {
  out.x_m = in.x_m;
  out.y_m = in.y_m;
  out.course_rad = in.course_rad;
  out.speed_mps = in.speed_mps;
  out.radius_m = in.radius_m;
  out.seen_ns = in.seen_ns;
  out.stale = in.stale;
}

void PutContact(const msgs::Contact& in, vfleet_wire_Contact& out, WireArena& /*arena*/, const FieldPath& path,
                Errors& errors) {
  PutString(in.contact_id, out.contact_id, path.Field("contact_id"), errors);
  ConvertEnum(in.source, msgs::ContactSource::kFleet, out.source, path.Field("source"), errors);
  PutString(in.name, out.name, path.Field("name"), errors);
  CopyPlainContact(in, out);
}

void GetContact(const vfleet_wire_Contact& in, msgs::Contact& out, const FieldPath& path, Errors& errors) {
  out.contact_id = GetString(in.contact_id);
  ConvertEnum(in.source, vfleet_wire_CONTACT_FLEET, out.source, path.Field("source"), errors);
  out.name = GetString(in.name);
  CopyPlainContact(in, out);
}

void PutList(const msgs::ContactList& in, vfleet_wire_ContactList& out, WireArena& arena, const FieldPath& path,
             Errors& errors) {
  PutString(in.source_id, out.source_id, path.Field("source_id"), errors);
  out.stamp_ns = in.stamp_ns;
  out.step = in.step;
  PutSequence(in.contacts, msgs::kMaxContacts, "contacts", out.contacts, arena, path.Field("contacts"), errors,
              PutContact);
  out.page = in.page;
  out.pages = in.pages;
  out.overflow = in.overflow;
  PutString(in.recipient_id, out.recipient_id, path.Field("recipient_id"), errors);
  out.range_m = in.range_m;
}

void GetList(const vfleet_wire_ContactList& in, msgs::ContactList& out, const FieldPath& path, Errors& errors) {
  out.source_id = GetString(in.source_id);
  out.stamp_ns = in.stamp_ns;
  out.step = in.step;
  GetSequence(in.contacts, msgs::kMaxContacts, "contacts", out.contacts, path.Field("contacts"), errors, GetContact);
  out.page = in.page;
  out.pages = in.pages;
  out.overflow = in.overflow;
  out.recipient_id = GetString(in.recipient_id);
  out.range_m = in.range_m;
}

}  // namespace

Errors ToWire(const msgs::ContactList& in, vfleet_wire_ContactList& out, WireArena& arena) {
  return PutMessage(in, "ContactList", out, arena, PutList);
}
Result<msgs::ContactList> FromWire(const vfleet_wire_ContactList& in) {
  return ConvertMessage<msgs::ContactList>(in, "ContactList", GetList);
}

}  // namespace vfleet::transport::cyclonedds
