<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test fixture: two participant profiles, neither marked default: ambiguous, the bus must refuse it. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="vfleet_test_first"><rtps><useBuiltinTransports>false</useBuiltinTransports></rtps></participant>
    <participant profile_name="vfleet_test_second"><rtps><useBuiltinTransports>false</useBuiltinTransports></rtps></participant>
  </profiles>
</dds>
