impl serde::Serialize for AddFramesRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        if self.frame.is_some() {
            len += 1;
        }
        if self.starts_trajectory {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.AddFramesRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        if let Some(v) = self.frame.as_ref() {
            struct_ser.serialize_field("frame", v)?;
        }
        if self.starts_trajectory {
            struct_ser.serialize_field("startsTrajectory", &self.starts_trajectory)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for AddFramesRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
            "frame",
            "starts_trajectory",
            "startsTrajectory",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
            Frame,
            StartsTrajectory,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            "frame" => Ok(GeneratedField::Frame),
                            "startsTrajectory" | "starts_trajectory" => Ok(GeneratedField::StartsTrajectory),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = AddFramesRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.AddFramesRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<AddFramesRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                let mut frame__ = None;
                let mut starts_trajectory__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Frame => {
                            if frame__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frame"));
                            }
                            frame__ = map_.next_value()?;
                        }
                        GeneratedField::StartsTrajectory => {
                            if starts_trajectory__.is_some() {
                                return Err(serde::de::Error::duplicate_field("startsTrajectory"));
                            }
                            starts_trajectory__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(AddFramesRequest {
                    session_id: session_id__.unwrap_or_default(),
                    frame: frame__,
                    starts_trajectory: starts_trajectory__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.AddFramesRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for AddFramesResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.received != 0 {
            len += 1;
        }
        if self.kept != 0 {
            len += 1;
        }
        if self.dropped_by_sampling != 0 {
            len += 1;
        }
        if self.dropped_black != 0 {
            len += 1;
        }
        if self.dropped_duplicate != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.AddFramesResponse", len)?;
        if self.received != 0 {
            struct_ser.serialize_field("received", &self.received)?;
        }
        if self.kept != 0 {
            struct_ser.serialize_field("kept", &self.kept)?;
        }
        if self.dropped_by_sampling != 0 {
            struct_ser.serialize_field("droppedBySampling", &self.dropped_by_sampling)?;
        }
        if self.dropped_black != 0 {
            struct_ser.serialize_field("droppedBlack", &self.dropped_black)?;
        }
        if self.dropped_duplicate != 0 {
            struct_ser.serialize_field("droppedDuplicate", &self.dropped_duplicate)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for AddFramesResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "received",
            "kept",
            "dropped_by_sampling",
            "droppedBySampling",
            "dropped_black",
            "droppedBlack",
            "dropped_duplicate",
            "droppedDuplicate",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Received,
            Kept,
            DroppedBySampling,
            DroppedBlack,
            DroppedDuplicate,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "received" => Ok(GeneratedField::Received),
                            "kept" => Ok(GeneratedField::Kept),
                            "droppedBySampling" | "dropped_by_sampling" => Ok(GeneratedField::DroppedBySampling),
                            "droppedBlack" | "dropped_black" => Ok(GeneratedField::DroppedBlack),
                            "droppedDuplicate" | "dropped_duplicate" => Ok(GeneratedField::DroppedDuplicate),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = AddFramesResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.AddFramesResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<AddFramesResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut received__ = None;
                let mut kept__ = None;
                let mut dropped_by_sampling__ = None;
                let mut dropped_black__ = None;
                let mut dropped_duplicate__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Received => {
                            if received__.is_some() {
                                return Err(serde::de::Error::duplicate_field("received"));
                            }
                            received__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Kept => {
                            if kept__.is_some() {
                                return Err(serde::de::Error::duplicate_field("kept"));
                            }
                            kept__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::DroppedBySampling => {
                            if dropped_by_sampling__.is_some() {
                                return Err(serde::de::Error::duplicate_field("droppedBySampling"));
                            }
                            dropped_by_sampling__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::DroppedBlack => {
                            if dropped_black__.is_some() {
                                return Err(serde::de::Error::duplicate_field("droppedBlack"));
                            }
                            dropped_black__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::DroppedDuplicate => {
                            if dropped_duplicate__.is_some() {
                                return Err(serde::de::Error::duplicate_field("droppedDuplicate"));
                            }
                            dropped_duplicate__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(AddFramesResponse {
                    received: received__.unwrap_or_default(),
                    kept: kept__.unwrap_or_default(),
                    dropped_by_sampling: dropped_by_sampling__.unwrap_or_default(),
                    dropped_black: dropped_black__.unwrap_or_default(),
                    dropped_duplicate: dropped_duplicate__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.AddFramesResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for AgentNode {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.position.is_some() {
            len += 1;
        }
        if self.yaw_rad != 0. {
            len += 1;
        }
        if !self.region_id.is_empty() {
            len += 1;
        }
        if !self.room_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.AgentNode", len)?;
        if let Some(v) = self.position.as_ref() {
            struct_ser.serialize_field("position", v)?;
        }
        if self.yaw_rad != 0. {
            struct_ser.serialize_field("yawRad", &self.yaw_rad)?;
        }
        if !self.region_id.is_empty() {
            struct_ser.serialize_field("regionId", &self.region_id)?;
        }
        if !self.room_id.is_empty() {
            struct_ser.serialize_field("roomId", &self.room_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for AgentNode {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "position",
            "yaw_rad",
            "yawRad",
            "region_id",
            "regionId",
            "room_id",
            "roomId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Position,
            YawRad,
            RegionId,
            RoomId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "position" => Ok(GeneratedField::Position),
                            "yawRad" | "yaw_rad" => Ok(GeneratedField::YawRad),
                            "regionId" | "region_id" => Ok(GeneratedField::RegionId),
                            "roomId" | "room_id" => Ok(GeneratedField::RoomId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = AgentNode;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.AgentNode")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<AgentNode, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut position__ = None;
                let mut yaw_rad__ = None;
                let mut region_id__ = None;
                let mut room_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Position => {
                            if position__.is_some() {
                                return Err(serde::de::Error::duplicate_field("position"));
                            }
                            position__ = map_.next_value()?;
                        }
                        GeneratedField::YawRad => {
                            if yaw_rad__.is_some() {
                                return Err(serde::de::Error::duplicate_field("yawRad"));
                            }
                            yaw_rad__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::RegionId => {
                            if region_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("regionId"));
                            }
                            region_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::RoomId => {
                            if room_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("roomId"));
                            }
                            room_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(AgentNode {
                    position: position__,
                    yaw_rad: yaw_rad__.unwrap_or_default(),
                    region_id: region_id__.unwrap_or_default(),
                    room_id: room_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.AgentNode", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for Box3 {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.min.is_some() {
            len += 1;
        }
        if self.max.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.Box3", len)?;
        if let Some(v) = self.min.as_ref() {
            struct_ser.serialize_field("min", v)?;
        }
        if let Some(v) = self.max.as_ref() {
            struct_ser.serialize_field("max", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for Box3 {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "min",
            "max",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Min,
            Max,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "min" => Ok(GeneratedField::Min),
                            "max" => Ok(GeneratedField::Max),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = Box3;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.Box3")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<Box3, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut min__ = None;
                let mut max__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Min => {
                            if min__.is_some() {
                                return Err(serde::de::Error::duplicate_field("min"));
                            }
                            min__ = map_.next_value()?;
                        }
                        GeneratedField::Max => {
                            if max__.is_some() {
                                return Err(serde::de::Error::duplicate_field("max"));
                            }
                            max__ = map_.next_value()?;
                        }
                    }
                }
                Ok(Box3 {
                    min: min__,
                    max: max__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.Box3", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for BuildingNode {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.id.is_empty() {
            len += 1;
        }
        if self.position.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.BuildingNode", len)?;
        if !self.id.is_empty() {
            struct_ser.serialize_field("id", &self.id)?;
        }
        if let Some(v) = self.position.as_ref() {
            struct_ser.serialize_field("position", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for BuildingNode {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "id",
            "position",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Id,
            Position,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "id" => Ok(GeneratedField::Id),
                            "position" => Ok(GeneratedField::Position),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = BuildingNode;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.BuildingNode")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<BuildingNode, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut id__ = None;
                let mut position__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Id => {
                            if id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("id"));
                            }
                            id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Position => {
                            if position__.is_some() {
                                return Err(serde::de::Error::duplicate_field("position"));
                            }
                            position__ = map_.next_value()?;
                        }
                    }
                }
                Ok(BuildingNode {
                    id: id__.unwrap_or_default(),
                    position: position__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.BuildingNode", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for CameraIntrinsics {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.width != 0 {
            len += 1;
        }
        if self.height != 0 {
            len += 1;
        }
        if self.fx != 0. {
            len += 1;
        }
        if self.fy != 0. {
            len += 1;
        }
        if self.cx != 0. {
            len += 1;
        }
        if self.cy != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.CameraIntrinsics", len)?;
        if self.width != 0 {
            struct_ser.serialize_field("width", &self.width)?;
        }
        if self.height != 0 {
            struct_ser.serialize_field("height", &self.height)?;
        }
        if self.fx != 0. {
            struct_ser.serialize_field("fx", &self.fx)?;
        }
        if self.fy != 0. {
            struct_ser.serialize_field("fy", &self.fy)?;
        }
        if self.cx != 0. {
            struct_ser.serialize_field("cx", &self.cx)?;
        }
        if self.cy != 0. {
            struct_ser.serialize_field("cy", &self.cy)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for CameraIntrinsics {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "width",
            "height",
            "fx",
            "fy",
            "cx",
            "cy",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Width,
            Height,
            Fx,
            Fy,
            Cx,
            Cy,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "width" => Ok(GeneratedField::Width),
                            "height" => Ok(GeneratedField::Height),
                            "fx" => Ok(GeneratedField::Fx),
                            "fy" => Ok(GeneratedField::Fy),
                            "cx" => Ok(GeneratedField::Cx),
                            "cy" => Ok(GeneratedField::Cy),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = CameraIntrinsics;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.CameraIntrinsics")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<CameraIntrinsics, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut width__ = None;
                let mut height__ = None;
                let mut fx__ = None;
                let mut fy__ = None;
                let mut cx__ = None;
                let mut cy__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Width => {
                            if width__.is_some() {
                                return Err(serde::de::Error::duplicate_field("width"));
                            }
                            width__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Height => {
                            if height__.is_some() {
                                return Err(serde::de::Error::duplicate_field("height"));
                            }
                            height__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Fx => {
                            if fx__.is_some() {
                                return Err(serde::de::Error::duplicate_field("fx"));
                            }
                            fx__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Fy => {
                            if fy__.is_some() {
                                return Err(serde::de::Error::duplicate_field("fy"));
                            }
                            fy__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Cx => {
                            if cx__.is_some() {
                                return Err(serde::de::Error::duplicate_field("cx"));
                            }
                            cx__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Cy => {
                            if cy__.is_some() {
                                return Err(serde::de::Error::duplicate_field("cy"));
                            }
                            cy__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(CameraIntrinsics {
                    width: width__.unwrap_or_default(),
                    height: height__.unwrap_or_default(),
                    fx: fx__.unwrap_or_default(),
                    fy: fy__.unwrap_or_default(),
                    cx: cx__.unwrap_or_default(),
                    cy: cy__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.CameraIntrinsics", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for CellState {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        let variant = match self {
            Self::Unspecified => "CELL_STATE_UNSPECIFIED",
            Self::Unexplored => "CELL_STATE_UNEXPLORED",
            Self::Free => "CELL_STATE_FREE",
            Self::Occupied => "CELL_STATE_OCCUPIED",
        };
        serializer.serialize_str(variant)
    }
}
impl<'de> serde::Deserialize<'de> for CellState {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "CELL_STATE_UNSPECIFIED",
            "CELL_STATE_UNEXPLORED",
            "CELL_STATE_FREE",
            "CELL_STATE_OCCUPIED",
        ];

        struct GeneratedVisitor;

        impl serde::de::Visitor<'_> for GeneratedVisitor {
            type Value = CellState;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(formatter, "expected one of: {:?}", &FIELDS)
            }

            fn visit_i64<E>(self, v: i64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Signed(v), &self)
                    })
            }

            fn visit_u64<E>(self, v: u64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Unsigned(v), &self)
                    })
            }

            fn visit_str<E>(self, value: &str) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                match value {
                    "CELL_STATE_UNSPECIFIED" => Ok(CellState::Unspecified),
                    "CELL_STATE_UNEXPLORED" => Ok(CellState::Unexplored),
                    "CELL_STATE_FREE" => Ok(CellState::Free),
                    "CELL_STATE_OCCUPIED" => Ok(CellState::Occupied),
                    _ => Err(serde::de::Error::unknown_variant(value, FIELDS)),
                }
            }
        }
        deserializer.deserialize_any(GeneratedVisitor)
    }
}
impl serde::Serialize for CloseEnvironmentSessionRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.CloseEnvironmentSessionRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for CloseEnvironmentSessionRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = CloseEnvironmentSessionRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.CloseEnvironmentSessionRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<CloseEnvironmentSessionRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(CloseEnvironmentSessionRequest {
                    session_id: session_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.CloseEnvironmentSessionRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for CloseEnvironmentSessionResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let len = 0;
        let struct_ser = serializer.serialize_struct("grapheqa.v1.CloseEnvironmentSessionResponse", len)?;
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for CloseEnvironmentSessionResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                            Err(serde::de::Error::unknown_field(value, FIELDS))
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = CloseEnvironmentSessionResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.CloseEnvironmentSessionResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<CloseEnvironmentSessionResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                while map_.next_key::<GeneratedField>()?.is_some() {
                    let _ = map_.next_value::<serde::de::IgnoredAny>()?;
                }
                Ok(CloseEnvironmentSessionResponse {
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.CloseEnvironmentSessionResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for DeleteMapSessionRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.DeleteMapSessionRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for DeleteMapSessionRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = DeleteMapSessionRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.DeleteMapSessionRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<DeleteMapSessionRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(DeleteMapSessionRequest {
                    session_id: session_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.DeleteMapSessionRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for DeleteMapSessionResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let len = 0;
        let struct_ser = serializer.serialize_struct("grapheqa.v1.DeleteMapSessionResponse", len)?;
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for DeleteMapSessionResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                            Err(serde::de::Error::unknown_field(value, FIELDS))
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = DeleteMapSessionResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.DeleteMapSessionResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<DeleteMapSessionResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                while map_.next_key::<GeneratedField>()?.is_some() {
                    let _ = map_.next_value::<serde::de::IgnoredAny>()?;
                }
                Ok(DeleteMapSessionResponse {
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.DeleteMapSessionResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for DeleteMemorySessionRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.DeleteMemorySessionRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for DeleteMemorySessionRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = DeleteMemorySessionRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.DeleteMemorySessionRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<DeleteMemorySessionRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(DeleteMemorySessionRequest {
                    session_id: session_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.DeleteMemorySessionRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for DeleteMemorySessionResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let len = 0;
        let struct_ser = serializer.serialize_struct("grapheqa.v1.DeleteMemorySessionResponse", len)?;
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for DeleteMemorySessionResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                            Err(serde::de::Error::unknown_field(value, FIELDS))
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = DeleteMemorySessionResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.DeleteMemorySessionResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<DeleteMemorySessionResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                while map_.next_key::<GeneratedField>()?.is_some() {
                    let _ = map_.next_value::<serde::de::IgnoredAny>()?;
                }
                Ok(DeleteMemorySessionResponse {
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.DeleteMemorySessionResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for DepthEncoding {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        let variant = match self {
            Self::Unspecified => "DEPTH_ENCODING_UNSPECIFIED",
            Self::U16Mm => "DEPTH_ENCODING_U16_MM",
            Self::F32M => "DEPTH_ENCODING_F32_M",
        };
        serializer.serialize_str(variant)
    }
}
impl<'de> serde::Deserialize<'de> for DepthEncoding {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "DEPTH_ENCODING_UNSPECIFIED",
            "DEPTH_ENCODING_U16_MM",
            "DEPTH_ENCODING_F32_M",
        ];

        struct GeneratedVisitor;

        impl serde::de::Visitor<'_> for GeneratedVisitor {
            type Value = DepthEncoding;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(formatter, "expected one of: {:?}", &FIELDS)
            }

            fn visit_i64<E>(self, v: i64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Signed(v), &self)
                    })
            }

            fn visit_u64<E>(self, v: u64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Unsigned(v), &self)
                    })
            }

            fn visit_str<E>(self, value: &str) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                match value {
                    "DEPTH_ENCODING_UNSPECIFIED" => Ok(DepthEncoding::Unspecified),
                    "DEPTH_ENCODING_U16_MM" => Ok(DepthEncoding::U16Mm),
                    "DEPTH_ENCODING_F32_M" => Ok(DepthEncoding::F32M),
                    _ => Err(serde::de::Error::unknown_variant(value, FIELDS)),
                }
            }
        }
        deserializer.deserialize_any(GeneratedVisitor)
    }
}
impl serde::Serialize for DepthImage {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.width != 0 {
            len += 1;
        }
        if self.height != 0 {
            len += 1;
        }
        if self.encoding != 0 {
            len += 1;
        }
        if !self.data.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.DepthImage", len)?;
        if self.width != 0 {
            struct_ser.serialize_field("width", &self.width)?;
        }
        if self.height != 0 {
            struct_ser.serialize_field("height", &self.height)?;
        }
        if self.encoding != 0 {
            let v = DepthEncoding::try_from(self.encoding)
                .map_err(|_| serde::ser::Error::custom(format!("Invalid variant {}", self.encoding)))?;
            struct_ser.serialize_field("encoding", &v)?;
        }
        if !self.data.is_empty() {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("data", pbjson::private::base64::encode(&self.data).as_str())?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for DepthImage {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "width",
            "height",
            "encoding",
            "data",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Width,
            Height,
            Encoding,
            Data,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "width" => Ok(GeneratedField::Width),
                            "height" => Ok(GeneratedField::Height),
                            "encoding" => Ok(GeneratedField::Encoding),
                            "data" => Ok(GeneratedField::Data),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = DepthImage;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.DepthImage")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<DepthImage, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut width__ = None;
                let mut height__ = None;
                let mut encoding__ = None;
                let mut data__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Width => {
                            if width__.is_some() {
                                return Err(serde::de::Error::duplicate_field("width"));
                            }
                            width__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Height => {
                            if height__.is_some() {
                                return Err(serde::de::Error::duplicate_field("height"));
                            }
                            height__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Encoding => {
                            if encoding__.is_some() {
                                return Err(serde::de::Error::duplicate_field("encoding"));
                            }
                            encoding__ = Some(map_.next_value::<DepthEncoding>()? as i32);
                        }
                        GeneratedField::Data => {
                            if data__.is_some() {
                                return Err(serde::de::Error::duplicate_field("data"));
                            }
                            data__ = 
                                Some(map_.next_value::<::pbjson::private::BytesDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(DepthImage {
                    width: width__.unwrap_or_default(),
                    height: height__.unwrap_or_default(),
                    encoding: encoding__.unwrap_or_default(),
                    data: data__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.DepthImage", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for EncodedImage {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.mime_type.is_empty() {
            len += 1;
        }
        if !self.data.is_empty() {
            len += 1;
        }
        if self.width != 0 {
            len += 1;
        }
        if self.height != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.EncodedImage", len)?;
        if !self.mime_type.is_empty() {
            struct_ser.serialize_field("mimeType", &self.mime_type)?;
        }
        if !self.data.is_empty() {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("data", pbjson::private::base64::encode(&self.data).as_str())?;
        }
        if self.width != 0 {
            struct_ser.serialize_field("width", &self.width)?;
        }
        if self.height != 0 {
            struct_ser.serialize_field("height", &self.height)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for EncodedImage {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "mime_type",
            "mimeType",
            "data",
            "width",
            "height",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            MimeType,
            Data,
            Width,
            Height,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "mimeType" | "mime_type" => Ok(GeneratedField::MimeType),
                            "data" => Ok(GeneratedField::Data),
                            "width" => Ok(GeneratedField::Width),
                            "height" => Ok(GeneratedField::Height),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = EncodedImage;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.EncodedImage")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<EncodedImage, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut mime_type__ = None;
                let mut data__ = None;
                let mut width__ = None;
                let mut height__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::MimeType => {
                            if mime_type__.is_some() {
                                return Err(serde::de::Error::duplicate_field("mimeType"));
                            }
                            mime_type__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Data => {
                            if data__.is_some() {
                                return Err(serde::de::Error::duplicate_field("data"));
                            }
                            data__ = 
                                Some(map_.next_value::<::pbjson::private::BytesDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Width => {
                            if width__.is_some() {
                                return Err(serde::de::Error::duplicate_field("width"));
                            }
                            width__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Height => {
                            if height__.is_some() {
                                return Err(serde::de::Error::duplicate_field("height"));
                            }
                            height__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(EncodedImage {
                    mime_type: mime_type__.unwrap_or_default(),
                    data: data__.unwrap_or_default(),
                    width: width__.unwrap_or_default(),
                    height: height__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.EncodedImage", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for EnvironmentTarget {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.scene.is_some() {
            len += 1;
        }
        if self.start_pose.is_some() {
            len += 1;
        }
        if !self.address.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.EnvironmentTarget", len)?;
        if let Some(v) = self.scene.as_ref() {
            struct_ser.serialize_field("scene", v)?;
        }
        if let Some(v) = self.start_pose.as_ref() {
            struct_ser.serialize_field("startPose", v)?;
        }
        if !self.address.is_empty() {
            struct_ser.serialize_field("address", &self.address)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for EnvironmentTarget {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "scene",
            "start_pose",
            "startPose",
            "address",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Scene,
            StartPose,
            Address,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "scene" => Ok(GeneratedField::Scene),
                            "startPose" | "start_pose" => Ok(GeneratedField::StartPose),
                            "address" => Ok(GeneratedField::Address),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = EnvironmentTarget;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.EnvironmentTarget")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<EnvironmentTarget, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut scene__ = None;
                let mut start_pose__ = None;
                let mut address__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Scene => {
                            if scene__.is_some() {
                                return Err(serde::de::Error::duplicate_field("scene"));
                            }
                            scene__ = map_.next_value()?;
                        }
                        GeneratedField::StartPose => {
                            if start_pose__.is_some() {
                                return Err(serde::de::Error::duplicate_field("startPose"));
                            }
                            start_pose__ = map_.next_value()?;
                        }
                        GeneratedField::Address => {
                            if address__.is_some() {
                                return Err(serde::de::Error::duplicate_field("address"));
                            }
                            address__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(EnvironmentTarget {
                    scene: scene__,
                    start_pose: start_pose__,
                    address: address__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.EnvironmentTarget", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for EpisodeFailed {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.stage.is_empty() {
            len += 1;
        }
        if !self.message.is_empty() {
            len += 1;
        }
        if self.partial.is_some() {
            len += 1;
        }
        if self.error.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.EpisodeFailed", len)?;
        if !self.stage.is_empty() {
            struct_ser.serialize_field("stage", &self.stage)?;
        }
        if !self.message.is_empty() {
            struct_ser.serialize_field("message", &self.message)?;
        }
        if let Some(v) = self.partial.as_ref() {
            struct_ser.serialize_field("partial", v)?;
        }
        if let Some(v) = self.error.as_ref() {
            struct_ser.serialize_field("error", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for EpisodeFailed {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "stage",
            "message",
            "partial",
            "error",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Stage,
            Message,
            Partial,
            Error,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "stage" => Ok(GeneratedField::Stage),
                            "message" => Ok(GeneratedField::Message),
                            "partial" => Ok(GeneratedField::Partial),
                            "error" => Ok(GeneratedField::Error),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = EpisodeFailed;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.EpisodeFailed")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<EpisodeFailed, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut stage__ = None;
                let mut message__ = None;
                let mut partial__ = None;
                let mut error__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Stage => {
                            if stage__.is_some() {
                                return Err(serde::de::Error::duplicate_field("stage"));
                            }
                            stage__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Message => {
                            if message__.is_some() {
                                return Err(serde::de::Error::duplicate_field("message"));
                            }
                            message__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Partial => {
                            if partial__.is_some() {
                                return Err(serde::de::Error::duplicate_field("partial"));
                            }
                            partial__ = map_.next_value()?;
                        }
                        GeneratedField::Error => {
                            if error__.is_some() {
                                return Err(serde::de::Error::duplicate_field("error"));
                            }
                            error__ = map_.next_value()?;
                        }
                    }
                }
                Ok(EpisodeFailed {
                    stage: stage__.unwrap_or_default(),
                    message: message__.unwrap_or_default(),
                    partial: partial__,
                    error: error__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.EpisodeFailed", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for EpisodeFinished {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.result.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.EpisodeFinished", len)?;
        if let Some(v) = self.result.as_ref() {
            struct_ser.serialize_field("result", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for EpisodeFinished {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "result",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Result,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "result" => Ok(GeneratedField::Result),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = EpisodeFinished;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.EpisodeFinished")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<EpisodeFinished, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut result__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Result => {
                            if result__.is_some() {
                                return Err(serde::de::Error::duplicate_field("result"));
                            }
                            result__ = map_.next_value()?;
                        }
                    }
                }
                Ok(EpisodeFinished {
                    result: result__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.EpisodeFinished", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for EpisodeRecord {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.episode_id.is_empty() {
            len += 1;
        }
        if self.state != 0 {
            len += 1;
        }
        if self.request.is_some() {
            len += 1;
        }
        if !self.events.is_empty() {
            len += 1;
        }
        if self.result.is_some() {
            len += 1;
        }
        if self.started_ns != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.EpisodeRecord", len)?;
        if !self.episode_id.is_empty() {
            struct_ser.serialize_field("episodeId", &self.episode_id)?;
        }
        if self.state != 0 {
            let v = EpisodeState::try_from(self.state)
                .map_err(|_| serde::ser::Error::custom(format!("Invalid variant {}", self.state)))?;
            struct_ser.serialize_field("state", &v)?;
        }
        if let Some(v) = self.request.as_ref() {
            struct_ser.serialize_field("request", v)?;
        }
        if !self.events.is_empty() {
            struct_ser.serialize_field("events", &self.events)?;
        }
        if let Some(v) = self.result.as_ref() {
            struct_ser.serialize_field("result", v)?;
        }
        if self.started_ns != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("startedNs", ToString::to_string(&self.started_ns).as_str())?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for EpisodeRecord {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "episode_id",
            "episodeId",
            "state",
            "request",
            "events",
            "result",
            "started_ns",
            "startedNs",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            EpisodeId,
            State,
            Request,
            Events,
            Result,
            StartedNs,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "episodeId" | "episode_id" => Ok(GeneratedField::EpisodeId),
                            "state" => Ok(GeneratedField::State),
                            "request" => Ok(GeneratedField::Request),
                            "events" => Ok(GeneratedField::Events),
                            "result" => Ok(GeneratedField::Result),
                            "startedNs" | "started_ns" => Ok(GeneratedField::StartedNs),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = EpisodeRecord;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.EpisodeRecord")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<EpisodeRecord, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut episode_id__ = None;
                let mut state__ = None;
                let mut request__ = None;
                let mut events__ = None;
                let mut result__ = None;
                let mut started_ns__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::EpisodeId => {
                            if episode_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("episodeId"));
                            }
                            episode_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::State => {
                            if state__.is_some() {
                                return Err(serde::de::Error::duplicate_field("state"));
                            }
                            state__ = Some(map_.next_value::<EpisodeState>()? as i32);
                        }
                        GeneratedField::Request => {
                            if request__.is_some() {
                                return Err(serde::de::Error::duplicate_field("request"));
                            }
                            request__ = map_.next_value()?;
                        }
                        GeneratedField::Events => {
                            if events__.is_some() {
                                return Err(serde::de::Error::duplicate_field("events"));
                            }
                            events__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Result => {
                            if result__.is_some() {
                                return Err(serde::de::Error::duplicate_field("result"));
                            }
                            result__ = map_.next_value()?;
                        }
                        GeneratedField::StartedNs => {
                            if started_ns__.is_some() {
                                return Err(serde::de::Error::duplicate_field("startedNs"));
                            }
                            started_ns__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(EpisodeRecord {
                    episode_id: episode_id__.unwrap_or_default(),
                    state: state__.unwrap_or_default(),
                    request: request__,
                    events: events__.unwrap_or_default(),
                    result: result__,
                    started_ns: started_ns__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.EpisodeRecord", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for EpisodeResult {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.answer.is_empty() {
            len += 1;
        }
        if self.confident {
            len += 1;
        }
        if self.planning_steps != 0 {
            len += 1;
        }
        if self.trajectory_length_m != 0. {
            len += 1;
        }
        if self.prompt_tokens != 0 {
            len += 1;
        }
        if self.completion_tokens != 0 {
            len += 1;
        }
        if !self.latencies.is_empty() {
            len += 1;
        }
        if self.success.is_some() {
            len += 1;
        }
        if !self.start_source.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.EpisodeResult", len)?;
        if !self.answer.is_empty() {
            struct_ser.serialize_field("answer", &self.answer)?;
        }
        if self.confident {
            struct_ser.serialize_field("confident", &self.confident)?;
        }
        if self.planning_steps != 0 {
            struct_ser.serialize_field("planningSteps", &self.planning_steps)?;
        }
        if self.trajectory_length_m != 0. {
            struct_ser.serialize_field("trajectoryLengthM", &self.trajectory_length_m)?;
        }
        if self.prompt_tokens != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("promptTokens", ToString::to_string(&self.prompt_tokens).as_str())?;
        }
        if self.completion_tokens != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("completionTokens", ToString::to_string(&self.completion_tokens).as_str())?;
        }
        if !self.latencies.is_empty() {
            struct_ser.serialize_field("latencies", &self.latencies)?;
        }
        if let Some(v) = self.success.as_ref() {
            struct_ser.serialize_field("success", v)?;
        }
        if !self.start_source.is_empty() {
            struct_ser.serialize_field("startSource", &self.start_source)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for EpisodeResult {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "answer",
            "confident",
            "planning_steps",
            "planningSteps",
            "trajectory_length_m",
            "trajectoryLengthM",
            "prompt_tokens",
            "promptTokens",
            "completion_tokens",
            "completionTokens",
            "latencies",
            "success",
            "start_source",
            "startSource",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Answer,
            Confident,
            PlanningSteps,
            TrajectoryLengthM,
            PromptTokens,
            CompletionTokens,
            Latencies,
            Success,
            StartSource,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "answer" => Ok(GeneratedField::Answer),
                            "confident" => Ok(GeneratedField::Confident),
                            "planningSteps" | "planning_steps" => Ok(GeneratedField::PlanningSteps),
                            "trajectoryLengthM" | "trajectory_length_m" => Ok(GeneratedField::TrajectoryLengthM),
                            "promptTokens" | "prompt_tokens" => Ok(GeneratedField::PromptTokens),
                            "completionTokens" | "completion_tokens" => Ok(GeneratedField::CompletionTokens),
                            "latencies" => Ok(GeneratedField::Latencies),
                            "success" => Ok(GeneratedField::Success),
                            "startSource" | "start_source" => Ok(GeneratedField::StartSource),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = EpisodeResult;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.EpisodeResult")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<EpisodeResult, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut answer__ = None;
                let mut confident__ = None;
                let mut planning_steps__ = None;
                let mut trajectory_length_m__ = None;
                let mut prompt_tokens__ = None;
                let mut completion_tokens__ = None;
                let mut latencies__ = None;
                let mut success__ = None;
                let mut start_source__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Answer => {
                            if answer__.is_some() {
                                return Err(serde::de::Error::duplicate_field("answer"));
                            }
                            answer__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Confident => {
                            if confident__.is_some() {
                                return Err(serde::de::Error::duplicate_field("confident"));
                            }
                            confident__ = Some(map_.next_value()?);
                        }
                        GeneratedField::PlanningSteps => {
                            if planning_steps__.is_some() {
                                return Err(serde::de::Error::duplicate_field("planningSteps"));
                            }
                            planning_steps__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::TrajectoryLengthM => {
                            if trajectory_length_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("trajectoryLengthM"));
                            }
                            trajectory_length_m__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::PromptTokens => {
                            if prompt_tokens__.is_some() {
                                return Err(serde::de::Error::duplicate_field("promptTokens"));
                            }
                            prompt_tokens__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::CompletionTokens => {
                            if completion_tokens__.is_some() {
                                return Err(serde::de::Error::duplicate_field("completionTokens"));
                            }
                            completion_tokens__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Latencies => {
                            if latencies__.is_some() {
                                return Err(serde::de::Error::duplicate_field("latencies"));
                            }
                            latencies__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Success => {
                            if success__.is_some() {
                                return Err(serde::de::Error::duplicate_field("success"));
                            }
                            success__ = map_.next_value()?;
                        }
                        GeneratedField::StartSource => {
                            if start_source__.is_some() {
                                return Err(serde::de::Error::duplicate_field("startSource"));
                            }
                            start_source__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(EpisodeResult {
                    answer: answer__.unwrap_or_default(),
                    confident: confident__.unwrap_or_default(),
                    planning_steps: planning_steps__.unwrap_or_default(),
                    trajectory_length_m: trajectory_length_m__.unwrap_or_default(),
                    prompt_tokens: prompt_tokens__.unwrap_or_default(),
                    completion_tokens: completion_tokens__.unwrap_or_default(),
                    latencies: latencies__.unwrap_or_default(),
                    success: success__,
                    start_source: start_source__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.EpisodeResult", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for EpisodeState {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        let variant = match self {
            Self::Unspecified => "EPISODE_STATE_UNSPECIFIED",
            Self::Running => "EPISODE_STATE_RUNNING",
            Self::Finished => "EPISODE_STATE_FINISHED",
            Self::Failed => "EPISODE_STATE_FAILED",
            Self::Cancelled => "EPISODE_STATE_CANCELLED",
        };
        serializer.serialize_str(variant)
    }
}
impl<'de> serde::Deserialize<'de> for EpisodeState {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "EPISODE_STATE_UNSPECIFIED",
            "EPISODE_STATE_RUNNING",
            "EPISODE_STATE_FINISHED",
            "EPISODE_STATE_FAILED",
            "EPISODE_STATE_CANCELLED",
        ];

        struct GeneratedVisitor;

        impl serde::de::Visitor<'_> for GeneratedVisitor {
            type Value = EpisodeState;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(formatter, "expected one of: {:?}", &FIELDS)
            }

            fn visit_i64<E>(self, v: i64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Signed(v), &self)
                    })
            }

            fn visit_u64<E>(self, v: u64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Unsigned(v), &self)
                    })
            }

            fn visit_str<E>(self, value: &str) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                match value {
                    "EPISODE_STATE_UNSPECIFIED" => Ok(EpisodeState::Unspecified),
                    "EPISODE_STATE_RUNNING" => Ok(EpisodeState::Running),
                    "EPISODE_STATE_FINISHED" => Ok(EpisodeState::Finished),
                    "EPISODE_STATE_FAILED" => Ok(EpisodeState::Failed),
                    "EPISODE_STATE_CANCELLED" => Ok(EpisodeState::Cancelled),
                    _ => Err(serde::de::Error::unknown_variant(value, FIELDS)),
                }
            }
        }
        deserializer.deserialize_any(GeneratedVisitor)
    }
}
impl serde::Serialize for ErrorStatus {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.code != 0 {
            len += 1;
        }
        if !self.message.is_empty() {
            len += 1;
        }
        if !self.reason.is_empty() {
            len += 1;
        }
        if !self.domain.is_empty() {
            len += 1;
        }
        if !self.metadata.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ErrorStatus", len)?;
        if self.code != 0 {
            struct_ser.serialize_field("code", &self.code)?;
        }
        if !self.message.is_empty() {
            struct_ser.serialize_field("message", &self.message)?;
        }
        if !self.reason.is_empty() {
            struct_ser.serialize_field("reason", &self.reason)?;
        }
        if !self.domain.is_empty() {
            struct_ser.serialize_field("domain", &self.domain)?;
        }
        if !self.metadata.is_empty() {
            struct_ser.serialize_field("metadata", &self.metadata)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ErrorStatus {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "code",
            "message",
            "reason",
            "domain",
            "metadata",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Code,
            Message,
            Reason,
            Domain,
            Metadata,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "code" => Ok(GeneratedField::Code),
                            "message" => Ok(GeneratedField::Message),
                            "reason" => Ok(GeneratedField::Reason),
                            "domain" => Ok(GeneratedField::Domain),
                            "metadata" => Ok(GeneratedField::Metadata),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ErrorStatus;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ErrorStatus")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ErrorStatus, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut code__ = None;
                let mut message__ = None;
                let mut reason__ = None;
                let mut domain__ = None;
                let mut metadata__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Code => {
                            if code__.is_some() {
                                return Err(serde::de::Error::duplicate_field("code"));
                            }
                            code__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Message => {
                            if message__.is_some() {
                                return Err(serde::de::Error::duplicate_field("message"));
                            }
                            message__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Reason => {
                            if reason__.is_some() {
                                return Err(serde::de::Error::duplicate_field("reason"));
                            }
                            reason__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Domain => {
                            if domain__.is_some() {
                                return Err(serde::de::Error::duplicate_field("domain"));
                            }
                            domain__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Metadata => {
                            if metadata__.is_some() {
                                return Err(serde::de::Error::duplicate_field("metadata"));
                            }
                            metadata__ = Some(
                                map_.next_value::<std::collections::HashMap<_, _>>()?
                            );
                        }
                    }
                }
                Ok(ErrorStatus {
                    code: code__.unwrap_or_default(),
                    message: message__.unwrap_or_default(),
                    reason: reason__.unwrap_or_default(),
                    domain: domain__.unwrap_or_default(),
                    metadata: metadata__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ErrorStatus", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ExecuteRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        if !self.poses.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ExecuteRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        if !self.poses.is_empty() {
            struct_ser.serialize_field("poses", &self.poses)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ExecuteRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
            "poses",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
            Poses,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            "poses" => Ok(GeneratedField::Poses),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ExecuteRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ExecuteRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ExecuteRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                let mut poses__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Poses => {
                            if poses__.is_some() {
                                return Err(serde::de::Error::duplicate_field("poses"));
                            }
                            poses__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(ExecuteRequest {
                    session_id: session_id__.unwrap_or_default(),
                    poses: poses__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ExecuteRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ExecuteResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.frame.is_some() {
            len += 1;
        }
        if self.distance_m != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ExecuteResponse", len)?;
        if let Some(v) = self.frame.as_ref() {
            struct_ser.serialize_field("frame", v)?;
        }
        if self.distance_m != 0. {
            struct_ser.serialize_field("distanceM", &self.distance_m)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ExecuteResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "frame",
            "distance_m",
            "distanceM",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Frame,
            DistanceM,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "frame" => Ok(GeneratedField::Frame),
                            "distanceM" | "distance_m" => Ok(GeneratedField::DistanceM),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ExecuteResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ExecuteResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ExecuteResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut frame__ = None;
                let mut distance_m__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Frame => {
                            if frame__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frame"));
                            }
                            frame__ = map_.next_value()?;
                        }
                        GeneratedField::DistanceM => {
                            if distance_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("distanceM"));
                            }
                            distance_m__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(ExecuteResponse {
                    frame: frame__,
                    distance_m: distance_m__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ExecuteResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for FloorSource {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        let variant = match self {
            Self::Unspecified => "FLOOR_SOURCE_UNSPECIFIED",
            Self::Request => "FLOOR_SOURCE_REQUEST",
            Self::Estimated => "FLOOR_SOURCE_ESTIMATED",
            Self::Default => "FLOOR_SOURCE_DEFAULT",
        };
        serializer.serialize_str(variant)
    }
}
impl<'de> serde::Deserialize<'de> for FloorSource {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "FLOOR_SOURCE_UNSPECIFIED",
            "FLOOR_SOURCE_REQUEST",
            "FLOOR_SOURCE_ESTIMATED",
            "FLOOR_SOURCE_DEFAULT",
        ];

        struct GeneratedVisitor;

        impl serde::de::Visitor<'_> for GeneratedVisitor {
            type Value = FloorSource;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(formatter, "expected one of: {:?}", &FIELDS)
            }

            fn visit_i64<E>(self, v: i64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Signed(v), &self)
                    })
            }

            fn visit_u64<E>(self, v: u64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Unsigned(v), &self)
                    })
            }

            fn visit_str<E>(self, value: &str) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                match value {
                    "FLOOR_SOURCE_UNSPECIFIED" => Ok(FloorSource::Unspecified),
                    "FLOOR_SOURCE_REQUEST" => Ok(FloorSource::Request),
                    "FLOOR_SOURCE_ESTIMATED" => Ok(FloorSource::Estimated),
                    "FLOOR_SOURCE_DEFAULT" => Ok(FloorSource::Default),
                    _ => Err(serde::de::Error::unknown_variant(value, FIELDS)),
                }
            }
        }
        deserializer.deserialize_any(GeneratedVisitor)
    }
}
impl serde::Serialize for FrontierNode {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.id.is_empty() {
            len += 1;
        }
        if self.position.is_some() {
            len += 1;
        }
        if self.unexplored_area_m2 != 0. {
            len += 1;
        }
        if !self.room_id.is_empty() {
            len += 1;
        }
        if !self.object_ids.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.FrontierNode", len)?;
        if !self.id.is_empty() {
            struct_ser.serialize_field("id", &self.id)?;
        }
        if let Some(v) = self.position.as_ref() {
            struct_ser.serialize_field("position", v)?;
        }
        if self.unexplored_area_m2 != 0. {
            struct_ser.serialize_field("unexploredAreaM2", &self.unexplored_area_m2)?;
        }
        if !self.room_id.is_empty() {
            struct_ser.serialize_field("roomId", &self.room_id)?;
        }
        if !self.object_ids.is_empty() {
            struct_ser.serialize_field("objectIds", &self.object_ids)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for FrontierNode {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "id",
            "position",
            "unexplored_area_m2",
            "unexploredAreaM2",
            "room_id",
            "roomId",
            "object_ids",
            "objectIds",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Id,
            Position,
            UnexploredAreaM2,
            RoomId,
            ObjectIds,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "id" => Ok(GeneratedField::Id),
                            "position" => Ok(GeneratedField::Position),
                            "unexploredAreaM2" | "unexplored_area_m2" => Ok(GeneratedField::UnexploredAreaM2),
                            "roomId" | "room_id" => Ok(GeneratedField::RoomId),
                            "objectIds" | "object_ids" => Ok(GeneratedField::ObjectIds),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = FrontierNode;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.FrontierNode")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<FrontierNode, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut id__ = None;
                let mut position__ = None;
                let mut unexplored_area_m2__ = None;
                let mut room_id__ = None;
                let mut object_ids__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Id => {
                            if id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("id"));
                            }
                            id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Position => {
                            if position__.is_some() {
                                return Err(serde::de::Error::duplicate_field("position"));
                            }
                            position__ = map_.next_value()?;
                        }
                        GeneratedField::UnexploredAreaM2 => {
                            if unexplored_area_m2__.is_some() {
                                return Err(serde::de::Error::duplicate_field("unexploredAreaM2"));
                            }
                            unexplored_area_m2__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::RoomId => {
                            if room_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("roomId"));
                            }
                            room_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ObjectIds => {
                            if object_ids__.is_some() {
                                return Err(serde::de::Error::duplicate_field("objectIds"));
                            }
                            object_ids__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(FrontierNode {
                    id: id__.unwrap_or_default(),
                    position: position__,
                    unexplored_area_m2: unexplored_area_m2__.unwrap_or_default(),
                    room_id: room_id__.unwrap_or_default(),
                    object_ids: object_ids__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.FrontierNode", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for GetEpisodeRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.episode_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.GetEpisodeRequest", len)?;
        if !self.episode_id.is_empty() {
            struct_ser.serialize_field("episodeId", &self.episode_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for GetEpisodeRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "episode_id",
            "episodeId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            EpisodeId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "episodeId" | "episode_id" => Ok(GeneratedField::EpisodeId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = GetEpisodeRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.GetEpisodeRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<GetEpisodeRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut episode_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::EpisodeId => {
                            if episode_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("episodeId"));
                            }
                            episode_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(GetEpisodeRequest {
                    episode_id: episode_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.GetEpisodeRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for GetEpisodeResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.record.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.GetEpisodeResponse", len)?;
        if let Some(v) = self.record.as_ref() {
            struct_ser.serialize_field("record", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for GetEpisodeResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "record",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Record,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "record" => Ok(GeneratedField::Record),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = GetEpisodeResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.GetEpisodeResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<GetEpisodeResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut record__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Record => {
                            if record__.is_some() {
                                return Err(serde::de::Error::duplicate_field("record"));
                            }
                            record__ = map_.next_value()?;
                        }
                    }
                }
                Ok(GetEpisodeResponse {
                    record: record__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.GetEpisodeResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for GetOccupancyRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.GetOccupancyRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for GetOccupancyRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = GetOccupancyRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.GetOccupancyRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<GetOccupancyRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(GetOccupancyRequest {
                    session_id: session_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.GetOccupancyRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for GetOccupancyResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.grid.is_some() {
            len += 1;
        }
        if !self.frontiers.is_empty() {
            len += 1;
        }
        if self.agent_pose.is_some() {
            len += 1;
        }
        if self.floor.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.GetOccupancyResponse", len)?;
        if let Some(v) = self.grid.as_ref() {
            struct_ser.serialize_field("grid", v)?;
        }
        if !self.frontiers.is_empty() {
            struct_ser.serialize_field("frontiers", &self.frontiers)?;
        }
        if let Some(v) = self.agent_pose.as_ref() {
            struct_ser.serialize_field("agentPose", v)?;
        }
        if let Some(v) = self.floor.as_ref() {
            struct_ser.serialize_field("floor", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for GetOccupancyResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "grid",
            "frontiers",
            "agent_pose",
            "agentPose",
            "floor",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Grid,
            Frontiers,
            AgentPose,
            Floor,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "grid" => Ok(GeneratedField::Grid),
                            "frontiers" => Ok(GeneratedField::Frontiers),
                            "agentPose" | "agent_pose" => Ok(GeneratedField::AgentPose),
                            "floor" => Ok(GeneratedField::Floor),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = GetOccupancyResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.GetOccupancyResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<GetOccupancyResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut grid__ = None;
                let mut frontiers__ = None;
                let mut agent_pose__ = None;
                let mut floor__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Grid => {
                            if grid__.is_some() {
                                return Err(serde::de::Error::duplicate_field("grid"));
                            }
                            grid__ = map_.next_value()?;
                        }
                        GeneratedField::Frontiers => {
                            if frontiers__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frontiers"));
                            }
                            frontiers__ = Some(map_.next_value()?);
                        }
                        GeneratedField::AgentPose => {
                            if agent_pose__.is_some() {
                                return Err(serde::de::Error::duplicate_field("agentPose"));
                            }
                            agent_pose__ = map_.next_value()?;
                        }
                        GeneratedField::Floor => {
                            if floor__.is_some() {
                                return Err(serde::de::Error::duplicate_field("floor"));
                            }
                            floor__ = map_.next_value()?;
                        }
                    }
                }
                Ok(GetOccupancyResponse {
                    grid: grid__,
                    frontiers: frontiers__.unwrap_or_default(),
                    agent_pose: agent_pose__,
                    floor: floor__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.GetOccupancyResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for GetSceneGraphRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        if self.include_prompt_form {
            len += 1;
        }
        if self.include_spark_dsg {
            len += 1;
        }
        if self.omit_frontier_object_edges {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.GetSceneGraphRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        if self.include_prompt_form {
            struct_ser.serialize_field("includePromptForm", &self.include_prompt_form)?;
        }
        if self.include_spark_dsg {
            struct_ser.serialize_field("includeSparkDsg", &self.include_spark_dsg)?;
        }
        if self.omit_frontier_object_edges {
            struct_ser.serialize_field("omitFrontierObjectEdges", &self.omit_frontier_object_edges)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for GetSceneGraphRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
            "include_prompt_form",
            "includePromptForm",
            "include_spark_dsg",
            "includeSparkDsg",
            "omit_frontier_object_edges",
            "omitFrontierObjectEdges",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
            IncludePromptForm,
            IncludeSparkDsg,
            OmitFrontierObjectEdges,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            "includePromptForm" | "include_prompt_form" => Ok(GeneratedField::IncludePromptForm),
                            "includeSparkDsg" | "include_spark_dsg" => Ok(GeneratedField::IncludeSparkDsg),
                            "omitFrontierObjectEdges" | "omit_frontier_object_edges" => Ok(GeneratedField::OmitFrontierObjectEdges),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = GetSceneGraphRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.GetSceneGraphRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<GetSceneGraphRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                let mut include_prompt_form__ = None;
                let mut include_spark_dsg__ = None;
                let mut omit_frontier_object_edges__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::IncludePromptForm => {
                            if include_prompt_form__.is_some() {
                                return Err(serde::de::Error::duplicate_field("includePromptForm"));
                            }
                            include_prompt_form__ = Some(map_.next_value()?);
                        }
                        GeneratedField::IncludeSparkDsg => {
                            if include_spark_dsg__.is_some() {
                                return Err(serde::de::Error::duplicate_field("includeSparkDsg"));
                            }
                            include_spark_dsg__ = Some(map_.next_value()?);
                        }
                        GeneratedField::OmitFrontierObjectEdges => {
                            if omit_frontier_object_edges__.is_some() {
                                return Err(serde::de::Error::duplicate_field("omitFrontierObjectEdges"));
                            }
                            omit_frontier_object_edges__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(GetSceneGraphRequest {
                    session_id: session_id__.unwrap_or_default(),
                    include_prompt_form: include_prompt_form__.unwrap_or_default(),
                    include_spark_dsg: include_spark_dsg__.unwrap_or_default(),
                    omit_frontier_object_edges: omit_frontier_object_edges__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.GetSceneGraphRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for GetSceneGraphResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.graph.is_some() {
            len += 1;
        }
        if !self.prompt_form_json.is_empty() {
            len += 1;
        }
        if !self.spark_dsg_json.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.GetSceneGraphResponse", len)?;
        if let Some(v) = self.graph.as_ref() {
            struct_ser.serialize_field("graph", v)?;
        }
        if !self.prompt_form_json.is_empty() {
            struct_ser.serialize_field("promptFormJson", &self.prompt_form_json)?;
        }
        if !self.spark_dsg_json.is_empty() {
            struct_ser.serialize_field("sparkDsgJson", &self.spark_dsg_json)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for GetSceneGraphResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "graph",
            "prompt_form_json",
            "promptFormJson",
            "spark_dsg_json",
            "sparkDsgJson",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Graph,
            PromptFormJson,
            SparkDsgJson,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "graph" => Ok(GeneratedField::Graph),
                            "promptFormJson" | "prompt_form_json" => Ok(GeneratedField::PromptFormJson),
                            "sparkDsgJson" | "spark_dsg_json" => Ok(GeneratedField::SparkDsgJson),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = GetSceneGraphResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.GetSceneGraphResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<GetSceneGraphResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut graph__ = None;
                let mut prompt_form_json__ = None;
                let mut spark_dsg_json__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Graph => {
                            if graph__.is_some() {
                                return Err(serde::de::Error::duplicate_field("graph"));
                            }
                            graph__ = map_.next_value()?;
                        }
                        GeneratedField::PromptFormJson => {
                            if prompt_form_json__.is_some() {
                                return Err(serde::de::Error::duplicate_field("promptFormJson"));
                            }
                            prompt_form_json__ = Some(map_.next_value()?);
                        }
                        GeneratedField::SparkDsgJson => {
                            if spark_dsg_json__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sparkDsgJson"));
                            }
                            spark_dsg_json__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(GetSceneGraphResponse {
                    graph: graph__,
                    prompt_form_json: prompt_form_json__.unwrap_or_default(),
                    spark_dsg_json: spark_dsg_json__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.GetSceneGraphResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for GotoFrontierStep {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.frontier_id.is_empty() {
            len += 1;
        }
        if !self.explanation_frontier.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.GotoFrontierStep", len)?;
        if !self.frontier_id.is_empty() {
            struct_ser.serialize_field("frontierId", &self.frontier_id)?;
        }
        if !self.explanation_frontier.is_empty() {
            struct_ser.serialize_field("explanationFrontier", &self.explanation_frontier)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for GotoFrontierStep {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "frontier_id",
            "frontierId",
            "explanation_frontier",
            "explanationFrontier",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            FrontierId,
            ExplanationFrontier,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "frontierId" | "frontier_id" => Ok(GeneratedField::FrontierId),
                            "explanationFrontier" | "explanation_frontier" => Ok(GeneratedField::ExplanationFrontier),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = GotoFrontierStep;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.GotoFrontierStep")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<GotoFrontierStep, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut frontier_id__ = None;
                let mut explanation_frontier__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::FrontierId => {
                            if frontier_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frontierId"));
                            }
                            frontier_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ExplanationFrontier => {
                            if explanation_frontier__.is_some() {
                                return Err(serde::de::Error::duplicate_field("explanationFrontier"));
                            }
                            explanation_frontier__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(GotoFrontierStep {
                    frontier_id: frontier_id__.unwrap_or_default(),
                    explanation_frontier: explanation_frontier__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.GotoFrontierStep", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for GotoObjectStep {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.room_id.is_empty() {
            len += 1;
        }
        if !self.object_id.is_empty() {
            len += 1;
        }
        if !self.explanation_room.is_empty() {
            len += 1;
        }
        if !self.explanation_object.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.GotoObjectStep", len)?;
        if !self.room_id.is_empty() {
            struct_ser.serialize_field("roomId", &self.room_id)?;
        }
        if !self.object_id.is_empty() {
            struct_ser.serialize_field("objectId", &self.object_id)?;
        }
        if !self.explanation_room.is_empty() {
            struct_ser.serialize_field("explanationRoom", &self.explanation_room)?;
        }
        if !self.explanation_object.is_empty() {
            struct_ser.serialize_field("explanationObject", &self.explanation_object)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for GotoObjectStep {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "room_id",
            "roomId",
            "object_id",
            "objectId",
            "explanation_room",
            "explanationRoom",
            "explanation_object",
            "explanationObject",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            RoomId,
            ObjectId,
            ExplanationRoom,
            ExplanationObject,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "roomId" | "room_id" => Ok(GeneratedField::RoomId),
                            "objectId" | "object_id" => Ok(GeneratedField::ObjectId),
                            "explanationRoom" | "explanation_room" => Ok(GeneratedField::ExplanationRoom),
                            "explanationObject" | "explanation_object" => Ok(GeneratedField::ExplanationObject),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = GotoObjectStep;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.GotoObjectStep")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<GotoObjectStep, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut room_id__ = None;
                let mut object_id__ = None;
                let mut explanation_room__ = None;
                let mut explanation_object__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::RoomId => {
                            if room_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("roomId"));
                            }
                            room_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ObjectId => {
                            if object_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("objectId"));
                            }
                            object_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ExplanationRoom => {
                            if explanation_room__.is_some() {
                                return Err(serde::de::Error::duplicate_field("explanationRoom"));
                            }
                            explanation_room__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ExplanationObject => {
                            if explanation_object__.is_some() {
                                return Err(serde::de::Error::duplicate_field("explanationObject"));
                            }
                            explanation_object__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(GotoObjectStep {
                    room_id: room_id__.unwrap_or_default(),
                    object_id: object_id__.unwrap_or_default(),
                    explanation_room: explanation_room__.unwrap_or_default(),
                    explanation_object: explanation_object__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.GotoObjectStep", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for HistoryEntry {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.step != 0 {
            len += 1;
        }
        if !self.agent_state.is_empty() {
            len += 1;
        }
        if !self.answer.is_empty() {
            len += 1;
        }
        if self.is_confident {
            len += 1;
        }
        if self.confidence_level != 0. {
            len += 1;
        }
        if self.action.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.HistoryEntry", len)?;
        if self.step != 0 {
            struct_ser.serialize_field("step", &self.step)?;
        }
        if !self.agent_state.is_empty() {
            struct_ser.serialize_field("agentState", &self.agent_state)?;
        }
        if !self.answer.is_empty() {
            struct_ser.serialize_field("answer", &self.answer)?;
        }
        if self.is_confident {
            struct_ser.serialize_field("isConfident", &self.is_confident)?;
        }
        if self.confidence_level != 0. {
            struct_ser.serialize_field("confidenceLevel", &self.confidence_level)?;
        }
        if let Some(v) = self.action.as_ref() {
            struct_ser.serialize_field("action", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for HistoryEntry {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "step",
            "agent_state",
            "agentState",
            "answer",
            "is_confident",
            "isConfident",
            "confidence_level",
            "confidenceLevel",
            "action",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Step,
            AgentState,
            Answer,
            IsConfident,
            ConfidenceLevel,
            Action,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "step" => Ok(GeneratedField::Step),
                            "agentState" | "agent_state" => Ok(GeneratedField::AgentState),
                            "answer" => Ok(GeneratedField::Answer),
                            "isConfident" | "is_confident" => Ok(GeneratedField::IsConfident),
                            "confidenceLevel" | "confidence_level" => Ok(GeneratedField::ConfidenceLevel),
                            "action" => Ok(GeneratedField::Action),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = HistoryEntry;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.HistoryEntry")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<HistoryEntry, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut step__ = None;
                let mut agent_state__ = None;
                let mut answer__ = None;
                let mut is_confident__ = None;
                let mut confidence_level__ = None;
                let mut action__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Step => {
                            if step__.is_some() {
                                return Err(serde::de::Error::duplicate_field("step"));
                            }
                            step__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::AgentState => {
                            if agent_state__.is_some() {
                                return Err(serde::de::Error::duplicate_field("agentState"));
                            }
                            agent_state__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Answer => {
                            if answer__.is_some() {
                                return Err(serde::de::Error::duplicate_field("answer"));
                            }
                            answer__ = Some(map_.next_value()?);
                        }
                        GeneratedField::IsConfident => {
                            if is_confident__.is_some() {
                                return Err(serde::de::Error::duplicate_field("isConfident"));
                            }
                            is_confident__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ConfidenceLevel => {
                            if confidence_level__.is_some() {
                                return Err(serde::de::Error::duplicate_field("confidenceLevel"));
                            }
                            confidence_level__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Action => {
                            if action__.is_some() {
                                return Err(serde::de::Error::duplicate_field("action"));
                            }
                            action__ = map_.next_value()?;
                        }
                    }
                }
                Ok(HistoryEntry {
                    step: step__.unwrap_or_default(),
                    agent_state: agent_state__.unwrap_or_default(),
                    answer: answer__.unwrap_or_default(),
                    is_confident: is_confident__.unwrap_or_default(),
                    confidence_level: confidence_level__.unwrap_or_default(),
                    action: action__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.HistoryEntry", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ImageLayout {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        let variant = match self {
            Self::Unspecified => "IMAGE_LAYOUT_UNSPECIFIED",
            Self::Separate => "IMAGE_LAYOUT_SEPARATE",
            Self::Composite => "IMAGE_LAYOUT_COMPOSITE",
        };
        serializer.serialize_str(variant)
    }
}
impl<'de> serde::Deserialize<'de> for ImageLayout {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "IMAGE_LAYOUT_UNSPECIFIED",
            "IMAGE_LAYOUT_SEPARATE",
            "IMAGE_LAYOUT_COMPOSITE",
        ];

        struct GeneratedVisitor;

        impl serde::de::Visitor<'_> for GeneratedVisitor {
            type Value = ImageLayout;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(formatter, "expected one of: {:?}", &FIELDS)
            }

            fn visit_i64<E>(self, v: i64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Signed(v), &self)
                    })
            }

            fn visit_u64<E>(self, v: u64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Unsigned(v), &self)
                    })
            }

            fn visit_str<E>(self, value: &str) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                match value {
                    "IMAGE_LAYOUT_UNSPECIFIED" => Ok(ImageLayout::Unspecified),
                    "IMAGE_LAYOUT_SEPARATE" => Ok(ImageLayout::Separate),
                    "IMAGE_LAYOUT_COMPOSITE" => Ok(ImageLayout::Composite),
                    _ => Err(serde::de::Error::unknown_variant(value, FIELDS)),
                }
            }
        }
        deserializer.deserialize_any(GeneratedVisitor)
    }
}
impl serde::Serialize for InstanceLabel {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.instance_id != 0 {
            len += 1;
        }
        if !self.label.is_empty() {
            len += 1;
        }
        if self.score != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.InstanceLabel", len)?;
        if self.instance_id != 0 {
            struct_ser.serialize_field("instanceId", &self.instance_id)?;
        }
        if !self.label.is_empty() {
            struct_ser.serialize_field("label", &self.label)?;
        }
        if self.score != 0. {
            struct_ser.serialize_field("score", &self.score)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for InstanceLabel {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "instance_id",
            "instanceId",
            "label",
            "score",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            InstanceId,
            Label,
            Score,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "instanceId" | "instance_id" => Ok(GeneratedField::InstanceId),
                            "label" => Ok(GeneratedField::Label),
                            "score" => Ok(GeneratedField::Score),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = InstanceLabel;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.InstanceLabel")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<InstanceLabel, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut instance_id__ = None;
                let mut label__ = None;
                let mut score__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::InstanceId => {
                            if instance_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("instanceId"));
                            }
                            instance_id__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Label => {
                            if label__.is_some() {
                                return Err(serde::de::Error::duplicate_field("label"));
                            }
                            label__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Score => {
                            if score__.is_some() {
                                return Err(serde::de::Error::duplicate_field("score"));
                            }
                            score__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(InstanceLabel {
                    instance_id: instance_id__.unwrap_or_default(),
                    label: label__.unwrap_or_default(),
                    score: score__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.InstanceLabel", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for IntegrateRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        if self.frame.is_some() {
            len += 1;
        }
        if self.floor_z_m.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.IntegrateRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        if let Some(v) = self.frame.as_ref() {
            struct_ser.serialize_field("frame", v)?;
        }
        if let Some(v) = self.floor_z_m.as_ref() {
            struct_ser.serialize_field("floorZM", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for IntegrateRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
            "frame",
            "floor_z_m",
            "floorZM",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
            Frame,
            FloorZM,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            "frame" => Ok(GeneratedField::Frame),
                            "floorZM" | "floor_z_m" => Ok(GeneratedField::FloorZM),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = IntegrateRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.IntegrateRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<IntegrateRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                let mut frame__ = None;
                let mut floor_z_m__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Frame => {
                            if frame__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frame"));
                            }
                            frame__ = map_.next_value()?;
                        }
                        GeneratedField::FloorZM => {
                            if floor_z_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("floorZM"));
                            }
                            floor_z_m__ = 
                                map_.next_value::<::std::option::Option<::pbjson::private::NumberDeserialize<_>>>()?.map(|x| x.0)
                            ;
                        }
                    }
                }
                Ok(IntegrateRequest {
                    session_id: session_id__.unwrap_or_default(),
                    frame: frame__,
                    floor_z_m: floor_z_m__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.IntegrateRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for IntegrateResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.frame_index != 0 {
            len += 1;
        }
        if self.integrate_ms != 0. {
            len += 1;
        }
        if self.update_ms != 0. {
            len += 1;
        }
        if self.counts.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.IntegrateResponse", len)?;
        if self.frame_index != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("frameIndex", ToString::to_string(&self.frame_index).as_str())?;
        }
        if self.integrate_ms != 0. {
            struct_ser.serialize_field("integrateMs", &self.integrate_ms)?;
        }
        if self.update_ms != 0. {
            struct_ser.serialize_field("updateMs", &self.update_ms)?;
        }
        if let Some(v) = self.counts.as_ref() {
            struct_ser.serialize_field("counts", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for IntegrateResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "frame_index",
            "frameIndex",
            "integrate_ms",
            "integrateMs",
            "update_ms",
            "updateMs",
            "counts",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            FrameIndex,
            IntegrateMs,
            UpdateMs,
            Counts,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "frameIndex" | "frame_index" => Ok(GeneratedField::FrameIndex),
                            "integrateMs" | "integrate_ms" => Ok(GeneratedField::IntegrateMs),
                            "updateMs" | "update_ms" => Ok(GeneratedField::UpdateMs),
                            "counts" => Ok(GeneratedField::Counts),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = IntegrateResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.IntegrateResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<IntegrateResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut frame_index__ = None;
                let mut integrate_ms__ = None;
                let mut update_ms__ = None;
                let mut counts__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::FrameIndex => {
                            if frame_index__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frameIndex"));
                            }
                            frame_index__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::IntegrateMs => {
                            if integrate_ms__.is_some() {
                                return Err(serde::de::Error::duplicate_field("integrateMs"));
                            }
                            integrate_ms__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::UpdateMs => {
                            if update_ms__.is_some() {
                                return Err(serde::de::Error::duplicate_field("updateMs"));
                            }
                            update_ms__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Counts => {
                            if counts__.is_some() {
                                return Err(serde::de::Error::duplicate_field("counts"));
                            }
                            counts__ = map_.next_value()?;
                        }
                    }
                }
                Ok(IntegrateResponse {
                    frame_index: frame_index__.unwrap_or_default(),
                    integrate_ms: integrate_ms__.unwrap_or_default(),
                    update_ms: update_ms__.unwrap_or_default(),
                    counts: counts__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.IntegrateResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for JudgeAnswerRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.question.is_empty() {
            len += 1;
        }
        if !self.reference_answer.is_empty() {
            len += 1;
        }
        if !self.extra_answers.is_empty() {
            len += 1;
        }
        if !self.candidate_answer.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.JudgeAnswerRequest", len)?;
        if !self.question.is_empty() {
            struct_ser.serialize_field("question", &self.question)?;
        }
        if !self.reference_answer.is_empty() {
            struct_ser.serialize_field("referenceAnswer", &self.reference_answer)?;
        }
        if !self.extra_answers.is_empty() {
            struct_ser.serialize_field("extraAnswers", &self.extra_answers)?;
        }
        if !self.candidate_answer.is_empty() {
            struct_ser.serialize_field("candidateAnswer", &self.candidate_answer)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for JudgeAnswerRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "question",
            "reference_answer",
            "referenceAnswer",
            "extra_answers",
            "extraAnswers",
            "candidate_answer",
            "candidateAnswer",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Question,
            ReferenceAnswer,
            ExtraAnswers,
            CandidateAnswer,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "question" => Ok(GeneratedField::Question),
                            "referenceAnswer" | "reference_answer" => Ok(GeneratedField::ReferenceAnswer),
                            "extraAnswers" | "extra_answers" => Ok(GeneratedField::ExtraAnswers),
                            "candidateAnswer" | "candidate_answer" => Ok(GeneratedField::CandidateAnswer),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = JudgeAnswerRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.JudgeAnswerRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<JudgeAnswerRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut question__ = None;
                let mut reference_answer__ = None;
                let mut extra_answers__ = None;
                let mut candidate_answer__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Question => {
                            if question__.is_some() {
                                return Err(serde::de::Error::duplicate_field("question"));
                            }
                            question__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ReferenceAnswer => {
                            if reference_answer__.is_some() {
                                return Err(serde::de::Error::duplicate_field("referenceAnswer"));
                            }
                            reference_answer__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ExtraAnswers => {
                            if extra_answers__.is_some() {
                                return Err(serde::de::Error::duplicate_field("extraAnswers"));
                            }
                            extra_answers__ = Some(map_.next_value()?);
                        }
                        GeneratedField::CandidateAnswer => {
                            if candidate_answer__.is_some() {
                                return Err(serde::de::Error::duplicate_field("candidateAnswer"));
                            }
                            candidate_answer__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(JudgeAnswerRequest {
                    question: question__.unwrap_or_default(),
                    reference_answer: reference_answer__.unwrap_or_default(),
                    extra_answers: extra_answers__.unwrap_or_default(),
                    candidate_answer: candidate_answer__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.JudgeAnswerRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for JudgeAnswerResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.score != 0 {
            len += 1;
        }
        if self.usage.is_some() {
            len += 1;
        }
        if !self.raw_response.is_empty() {
            len += 1;
        }
        if !self.prompt.is_empty() {
            len += 1;
        }
        if self.rubric != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.JudgeAnswerResponse", len)?;
        if self.score != 0 {
            struct_ser.serialize_field("score", &self.score)?;
        }
        if let Some(v) = self.usage.as_ref() {
            struct_ser.serialize_field("usage", v)?;
        }
        if !self.raw_response.is_empty() {
            struct_ser.serialize_field("rawResponse", &self.raw_response)?;
        }
        if !self.prompt.is_empty() {
            struct_ser.serialize_field("prompt", &self.prompt)?;
        }
        if self.rubric != 0 {
            let v = JudgeRubric::try_from(self.rubric)
                .map_err(|_| serde::ser::Error::custom(format!("Invalid variant {}", self.rubric)))?;
            struct_ser.serialize_field("rubric", &v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for JudgeAnswerResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "score",
            "usage",
            "raw_response",
            "rawResponse",
            "prompt",
            "rubric",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Score,
            Usage,
            RawResponse,
            Prompt,
            Rubric,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "score" => Ok(GeneratedField::Score),
                            "usage" => Ok(GeneratedField::Usage),
                            "rawResponse" | "raw_response" => Ok(GeneratedField::RawResponse),
                            "prompt" => Ok(GeneratedField::Prompt),
                            "rubric" => Ok(GeneratedField::Rubric),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = JudgeAnswerResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.JudgeAnswerResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<JudgeAnswerResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut score__ = None;
                let mut usage__ = None;
                let mut raw_response__ = None;
                let mut prompt__ = None;
                let mut rubric__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Score => {
                            if score__.is_some() {
                                return Err(serde::de::Error::duplicate_field("score"));
                            }
                            score__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Usage => {
                            if usage__.is_some() {
                                return Err(serde::de::Error::duplicate_field("usage"));
                            }
                            usage__ = map_.next_value()?;
                        }
                        GeneratedField::RawResponse => {
                            if raw_response__.is_some() {
                                return Err(serde::de::Error::duplicate_field("rawResponse"));
                            }
                            raw_response__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Prompt => {
                            if prompt__.is_some() {
                                return Err(serde::de::Error::duplicate_field("prompt"));
                            }
                            prompt__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Rubric => {
                            if rubric__.is_some() {
                                return Err(serde::de::Error::duplicate_field("rubric"));
                            }
                            rubric__ = Some(map_.next_value::<JudgeRubric>()? as i32);
                        }
                    }
                }
                Ok(JudgeAnswerResponse {
                    score: score__.unwrap_or_default(),
                    usage: usage__,
                    raw_response: raw_response__.unwrap_or_default(),
                    prompt: prompt__.unwrap_or_default(),
                    rubric: rubric__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.JudgeAnswerResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for JudgeRubric {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        let variant = match self {
            Self::Unspecified => "JUDGE_RUBRIC_UNSPECIFIED",
            Self::OurPrompt => "JUDGE_RUBRIC_OUR_PROMPT",
            Self::OpenEqaPrompt => "JUDGE_RUBRIC_OPEN_EQA_PROMPT",
            Self::StringMatch => "JUDGE_RUBRIC_STRING_MATCH",
        };
        serializer.serialize_str(variant)
    }
}
impl<'de> serde::Deserialize<'de> for JudgeRubric {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "JUDGE_RUBRIC_UNSPECIFIED",
            "JUDGE_RUBRIC_OUR_PROMPT",
            "JUDGE_RUBRIC_OPEN_EQA_PROMPT",
            "JUDGE_RUBRIC_STRING_MATCH",
        ];

        struct GeneratedVisitor;

        impl serde::de::Visitor<'_> for GeneratedVisitor {
            type Value = JudgeRubric;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(formatter, "expected one of: {:?}", &FIELDS)
            }

            fn visit_i64<E>(self, v: i64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Signed(v), &self)
                    })
            }

            fn visit_u64<E>(self, v: u64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Unsigned(v), &self)
                    })
            }

            fn visit_str<E>(self, value: &str) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                match value {
                    "JUDGE_RUBRIC_UNSPECIFIED" => Ok(JudgeRubric::Unspecified),
                    "JUDGE_RUBRIC_OUR_PROMPT" => Ok(JudgeRubric::OurPrompt),
                    "JUDGE_RUBRIC_OPEN_EQA_PROMPT" => Ok(JudgeRubric::OpenEqaPrompt),
                    "JUDGE_RUBRIC_STRING_MATCH" => Ok(JudgeRubric::StringMatch),
                    _ => Err(serde::de::Error::unknown_variant(value, FIELDS)),
                }
            }
        }
        deserializer.deserialize_any(GeneratedVisitor)
    }
}
impl serde::Serialize for LabelRoomsRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.rooms.is_empty() {
            len += 1;
        }
        if !self.vocabulary.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.LabelRoomsRequest", len)?;
        if !self.rooms.is_empty() {
            struct_ser.serialize_field("rooms", &self.rooms)?;
        }
        if !self.vocabulary.is_empty() {
            struct_ser.serialize_field("vocabulary", &self.vocabulary)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for LabelRoomsRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "rooms",
            "vocabulary",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Rooms,
            Vocabulary,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "rooms" => Ok(GeneratedField::Rooms),
                            "vocabulary" => Ok(GeneratedField::Vocabulary),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = LabelRoomsRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.LabelRoomsRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<LabelRoomsRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut rooms__ = None;
                let mut vocabulary__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Rooms => {
                            if rooms__.is_some() {
                                return Err(serde::de::Error::duplicate_field("rooms"));
                            }
                            rooms__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Vocabulary => {
                            if vocabulary__.is_some() {
                                return Err(serde::de::Error::duplicate_field("vocabulary"));
                            }
                            vocabulary__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(LabelRoomsRequest {
                    rooms: rooms__.unwrap_or_default(),
                    vocabulary: vocabulary__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.LabelRoomsRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for LabelRoomsResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.labels.is_empty() {
            len += 1;
        }
        if self.usage.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.LabelRoomsResponse", len)?;
        if !self.labels.is_empty() {
            struct_ser.serialize_field("labels", &self.labels)?;
        }
        if let Some(v) = self.usage.as_ref() {
            struct_ser.serialize_field("usage", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for LabelRoomsResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "labels",
            "usage",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Labels,
            Usage,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "labels" => Ok(GeneratedField::Labels),
                            "usage" => Ok(GeneratedField::Usage),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = LabelRoomsResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.LabelRoomsResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<LabelRoomsResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut labels__ = None;
                let mut usage__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Labels => {
                            if labels__.is_some() {
                                return Err(serde::de::Error::duplicate_field("labels"));
                            }
                            labels__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Usage => {
                            if usage__.is_some() {
                                return Err(serde::de::Error::duplicate_field("usage"));
                            }
                            usage__ = map_.next_value()?;
                        }
                    }
                }
                Ok(LabelRoomsResponse {
                    labels: labels__.unwrap_or_default(),
                    usage: usage__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.LabelRoomsResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ListEpisodesRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let len = 0;
        let struct_ser = serializer.serialize_struct("grapheqa.v1.ListEpisodesRequest", len)?;
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ListEpisodesRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                            Err(serde::de::Error::unknown_field(value, FIELDS))
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ListEpisodesRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ListEpisodesRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ListEpisodesRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                while map_.next_key::<GeneratedField>()?.is_some() {
                    let _ = map_.next_value::<serde::de::IgnoredAny>()?;
                }
                Ok(ListEpisodesRequest {
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ListEpisodesRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ListEpisodesResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.records.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ListEpisodesResponse", len)?;
        if !self.records.is_empty() {
            struct_ser.serialize_field("records", &self.records)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ListEpisodesResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "records",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Records,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "records" => Ok(GeneratedField::Records),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ListEpisodesResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ListEpisodesResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ListEpisodesResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut records__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Records => {
                            if records__.is_some() {
                                return Err(serde::de::Error::duplicate_field("records"));
                            }
                            records__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(ListEpisodesResponse {
                    records: records__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ListEpisodesResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ListMapSessionsRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let len = 0;
        let struct_ser = serializer.serialize_struct("grapheqa.v1.ListMapSessionsRequest", len)?;
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ListMapSessionsRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                            Err(serde::de::Error::unknown_field(value, FIELDS))
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ListMapSessionsRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ListMapSessionsRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ListMapSessionsRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                while map_.next_key::<GeneratedField>()?.is_some() {
                    let _ = map_.next_value::<serde::de::IgnoredAny>()?;
                }
                Ok(ListMapSessionsRequest {
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ListMapSessionsRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ListMapSessionsResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_ids.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ListMapSessionsResponse", len)?;
        if !self.session_ids.is_empty() {
            struct_ser.serialize_field("sessionIds", &self.session_ids)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ListMapSessionsResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_ids",
            "sessionIds",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionIds,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionIds" | "session_ids" => Ok(GeneratedField::SessionIds),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ListMapSessionsResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ListMapSessionsResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ListMapSessionsResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_ids__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionIds => {
                            if session_ids__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionIds"));
                            }
                            session_ids__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(ListMapSessionsResponse {
                    session_ids: session_ids__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ListMapSessionsResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ListMemorySessionsRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let len = 0;
        let struct_ser = serializer.serialize_struct("grapheqa.v1.ListMemorySessionsRequest", len)?;
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ListMemorySessionsRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                            Err(serde::de::Error::unknown_field(value, FIELDS))
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ListMemorySessionsRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ListMemorySessionsRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ListMemorySessionsRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                while map_.next_key::<GeneratedField>()?.is_some() {
                    let _ = map_.next_value::<serde::de::IgnoredAny>()?;
                }
                Ok(ListMemorySessionsRequest {
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ListMemorySessionsRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ListMemorySessionsResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_ids.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ListMemorySessionsResponse", len)?;
        if !self.session_ids.is_empty() {
            struct_ser.serialize_field("sessionIds", &self.session_ids)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ListMemorySessionsResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_ids",
            "sessionIds",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionIds,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionIds" | "session_ids" => Ok(GeneratedField::SessionIds),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ListMemorySessionsResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ListMemorySessionsResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ListMemorySessionsResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_ids__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionIds => {
                            if session_ids__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionIds"));
                            }
                            session_ids__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(ListMemorySessionsResponse {
                    session_ids: session_ids__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ListMemorySessionsResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for LoopOverrides {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.max_steps.is_some() {
            len += 1;
        }
        if self.confidence_threshold.is_some() {
            len += 1;
        }
        if self.top_k.is_some() {
            len += 1;
        }
        if self.variant.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.LoopOverrides", len)?;
        if let Some(v) = self.max_steps.as_ref() {
            struct_ser.serialize_field("maxSteps", v)?;
        }
        if let Some(v) = self.confidence_threshold.as_ref() {
            struct_ser.serialize_field("confidenceThreshold", v)?;
        }
        if let Some(v) = self.top_k.as_ref() {
            struct_ser.serialize_field("topK", v)?;
        }
        if let Some(v) = self.variant.as_ref() {
            let v = Variant::try_from(*v)
                .map_err(|_| serde::ser::Error::custom(format!("Invalid variant {}", *v)))?;
            struct_ser.serialize_field("variant", &v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for LoopOverrides {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "max_steps",
            "maxSteps",
            "confidence_threshold",
            "confidenceThreshold",
            "top_k",
            "topK",
            "variant",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            MaxSteps,
            ConfidenceThreshold,
            TopK,
            Variant,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "maxSteps" | "max_steps" => Ok(GeneratedField::MaxSteps),
                            "confidenceThreshold" | "confidence_threshold" => Ok(GeneratedField::ConfidenceThreshold),
                            "topK" | "top_k" => Ok(GeneratedField::TopK),
                            "variant" => Ok(GeneratedField::Variant),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = LoopOverrides;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.LoopOverrides")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<LoopOverrides, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut max_steps__ = None;
                let mut confidence_threshold__ = None;
                let mut top_k__ = None;
                let mut variant__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::MaxSteps => {
                            if max_steps__.is_some() {
                                return Err(serde::de::Error::duplicate_field("maxSteps"));
                            }
                            max_steps__ = 
                                map_.next_value::<::std::option::Option<::pbjson::private::NumberDeserialize<_>>>()?.map(|x| x.0)
                            ;
                        }
                        GeneratedField::ConfidenceThreshold => {
                            if confidence_threshold__.is_some() {
                                return Err(serde::de::Error::duplicate_field("confidenceThreshold"));
                            }
                            confidence_threshold__ = 
                                map_.next_value::<::std::option::Option<::pbjson::private::NumberDeserialize<_>>>()?.map(|x| x.0)
                            ;
                        }
                        GeneratedField::TopK => {
                            if top_k__.is_some() {
                                return Err(serde::de::Error::duplicate_field("topK"));
                            }
                            top_k__ = 
                                map_.next_value::<::std::option::Option<::pbjson::private::NumberDeserialize<_>>>()?.map(|x| x.0)
                            ;
                        }
                        GeneratedField::Variant => {
                            if variant__.is_some() {
                                return Err(serde::de::Error::duplicate_field("variant"));
                            }
                            variant__ = map_.next_value::<::std::option::Option<Variant>>()?.map(|x| x as i32);
                        }
                    }
                }
                Ok(LoopOverrides {
                    max_steps: max_steps__,
                    confidence_threshold: confidence_threshold__,
                    top_k: top_k__,
                    variant: variant__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.LoopOverrides", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for MapCounts {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.blocks != 0 {
            len += 1;
        }
        if self.objects != 0 {
            len += 1;
        }
        if self.regions != 0 {
            len += 1;
        }
        if self.rooms != 0 {
            len += 1;
        }
        if self.frontiers != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.MapCounts", len)?;
        if self.blocks != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("blocks", ToString::to_string(&self.blocks).as_str())?;
        }
        if self.objects != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("objects", ToString::to_string(&self.objects).as_str())?;
        }
        if self.regions != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("regions", ToString::to_string(&self.regions).as_str())?;
        }
        if self.rooms != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("rooms", ToString::to_string(&self.rooms).as_str())?;
        }
        if self.frontiers != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("frontiers", ToString::to_string(&self.frontiers).as_str())?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for MapCounts {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "blocks",
            "objects",
            "regions",
            "rooms",
            "frontiers",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Blocks,
            Objects,
            Regions,
            Rooms,
            Frontiers,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "blocks" => Ok(GeneratedField::Blocks),
                            "objects" => Ok(GeneratedField::Objects),
                            "regions" => Ok(GeneratedField::Regions),
                            "rooms" => Ok(GeneratedField::Rooms),
                            "frontiers" => Ok(GeneratedField::Frontiers),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = MapCounts;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.MapCounts")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<MapCounts, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut blocks__ = None;
                let mut objects__ = None;
                let mut regions__ = None;
                let mut rooms__ = None;
                let mut frontiers__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Blocks => {
                            if blocks__.is_some() {
                                return Err(serde::de::Error::duplicate_field("blocks"));
                            }
                            blocks__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Objects => {
                            if objects__.is_some() {
                                return Err(serde::de::Error::duplicate_field("objects"));
                            }
                            objects__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Regions => {
                            if regions__.is_some() {
                                return Err(serde::de::Error::duplicate_field("regions"));
                            }
                            regions__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Rooms => {
                            if rooms__.is_some() {
                                return Err(serde::de::Error::duplicate_field("rooms"));
                            }
                            rooms__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Frontiers => {
                            if frontiers__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frontiers"));
                            }
                            frontiers__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(MapCounts {
                    blocks: blocks__.unwrap_or_default(),
                    objects: objects__.unwrap_or_default(),
                    regions: regions__.unwrap_or_default(),
                    rooms: rooms__.unwrap_or_default(),
                    frontiers: frontiers__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.MapCounts", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for MapFloor {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.z_m != 0. {
            len += 1;
        }
        if self.source != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.MapFloor", len)?;
        if self.z_m != 0. {
            struct_ser.serialize_field("zM", &self.z_m)?;
        }
        if self.source != 0 {
            let v = FloorSource::try_from(self.source)
                .map_err(|_| serde::ser::Error::custom(format!("Invalid variant {}", self.source)))?;
            struct_ser.serialize_field("source", &v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for MapFloor {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "z_m",
            "zM",
            "source",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            ZM,
            Source,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "zM" | "z_m" => Ok(GeneratedField::ZM),
                            "source" => Ok(GeneratedField::Source),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = MapFloor;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.MapFloor")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<MapFloor, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut z_m__ = None;
                let mut source__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::ZM => {
                            if z_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("zM"));
                            }
                            z_m__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Source => {
                            if source__.is_some() {
                                return Err(serde::de::Error::duplicate_field("source"));
                            }
                            source__ = Some(map_.next_value::<FloorSource>()? as i32);
                        }
                    }
                }
                Ok(MapFloor {
                    z_m: z_m__.unwrap_or_default(),
                    source: source__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.MapFloor", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for MapUpdated {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.step != 0 {
            len += 1;
        }
        if self.counts.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.MapUpdated", len)?;
        if self.step != 0 {
            struct_ser.serialize_field("step", &self.step)?;
        }
        if let Some(v) = self.counts.as_ref() {
            struct_ser.serialize_field("counts", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for MapUpdated {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "step",
            "counts",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Step,
            Counts,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "step" => Ok(GeneratedField::Step),
                            "counts" => Ok(GeneratedField::Counts),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = MapUpdated;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.MapUpdated")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<MapUpdated, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut step__ = None;
                let mut counts__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Step => {
                            if step__.is_some() {
                                return Err(serde::de::Error::duplicate_field("step"));
                            }
                            step__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Counts => {
                            if counts__.is_some() {
                                return Err(serde::de::Error::duplicate_field("counts"));
                            }
                            counts__ = map_.next_value()?;
                        }
                    }
                }
                Ok(MapUpdated {
                    step: step__.unwrap_or_default(),
                    counts: counts__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.MapUpdated", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ObjectNode {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.id.is_empty() {
            len += 1;
        }
        if !self.label.is_empty() {
            len += 1;
        }
        if self.centroid.is_some() {
            len += 1;
        }
        if self.bounding_box.is_some() {
            len += 1;
        }
        if self.color_r != 0 {
            len += 1;
        }
        if self.color_g != 0 {
            len += 1;
        }
        if self.color_b != 0 {
            len += 1;
        }
        if !self.color_name.is_empty() {
            len += 1;
        }
        if self.observation_count != 0 {
            len += 1;
        }
        if self.closest_view_m != 0. {
            len += 1;
        }
        if !self.region_id.is_empty() {
            len += 1;
        }
        if !self.room_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ObjectNode", len)?;
        if !self.id.is_empty() {
            struct_ser.serialize_field("id", &self.id)?;
        }
        if !self.label.is_empty() {
            struct_ser.serialize_field("label", &self.label)?;
        }
        if let Some(v) = self.centroid.as_ref() {
            struct_ser.serialize_field("centroid", v)?;
        }
        if let Some(v) = self.bounding_box.as_ref() {
            struct_ser.serialize_field("boundingBox", v)?;
        }
        if self.color_r != 0 {
            struct_ser.serialize_field("colorR", &self.color_r)?;
        }
        if self.color_g != 0 {
            struct_ser.serialize_field("colorG", &self.color_g)?;
        }
        if self.color_b != 0 {
            struct_ser.serialize_field("colorB", &self.color_b)?;
        }
        if !self.color_name.is_empty() {
            struct_ser.serialize_field("colorName", &self.color_name)?;
        }
        if self.observation_count != 0 {
            struct_ser.serialize_field("observationCount", &self.observation_count)?;
        }
        if self.closest_view_m != 0. {
            struct_ser.serialize_field("closestViewM", &self.closest_view_m)?;
        }
        if !self.region_id.is_empty() {
            struct_ser.serialize_field("regionId", &self.region_id)?;
        }
        if !self.room_id.is_empty() {
            struct_ser.serialize_field("roomId", &self.room_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ObjectNode {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "id",
            "label",
            "centroid",
            "bounding_box",
            "boundingBox",
            "color_r",
            "colorR",
            "color_g",
            "colorG",
            "color_b",
            "colorB",
            "color_name",
            "colorName",
            "observation_count",
            "observationCount",
            "closest_view_m",
            "closestViewM",
            "region_id",
            "regionId",
            "room_id",
            "roomId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Id,
            Label,
            Centroid,
            BoundingBox,
            ColorR,
            ColorG,
            ColorB,
            ColorName,
            ObservationCount,
            ClosestViewM,
            RegionId,
            RoomId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "id" => Ok(GeneratedField::Id),
                            "label" => Ok(GeneratedField::Label),
                            "centroid" => Ok(GeneratedField::Centroid),
                            "boundingBox" | "bounding_box" => Ok(GeneratedField::BoundingBox),
                            "colorR" | "color_r" => Ok(GeneratedField::ColorR),
                            "colorG" | "color_g" => Ok(GeneratedField::ColorG),
                            "colorB" | "color_b" => Ok(GeneratedField::ColorB),
                            "colorName" | "color_name" => Ok(GeneratedField::ColorName),
                            "observationCount" | "observation_count" => Ok(GeneratedField::ObservationCount),
                            "closestViewM" | "closest_view_m" => Ok(GeneratedField::ClosestViewM),
                            "regionId" | "region_id" => Ok(GeneratedField::RegionId),
                            "roomId" | "room_id" => Ok(GeneratedField::RoomId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ObjectNode;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ObjectNode")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ObjectNode, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut id__ = None;
                let mut label__ = None;
                let mut centroid__ = None;
                let mut bounding_box__ = None;
                let mut color_r__ = None;
                let mut color_g__ = None;
                let mut color_b__ = None;
                let mut color_name__ = None;
                let mut observation_count__ = None;
                let mut closest_view_m__ = None;
                let mut region_id__ = None;
                let mut room_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Id => {
                            if id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("id"));
                            }
                            id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Label => {
                            if label__.is_some() {
                                return Err(serde::de::Error::duplicate_field("label"));
                            }
                            label__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Centroid => {
                            if centroid__.is_some() {
                                return Err(serde::de::Error::duplicate_field("centroid"));
                            }
                            centroid__ = map_.next_value()?;
                        }
                        GeneratedField::BoundingBox => {
                            if bounding_box__.is_some() {
                                return Err(serde::de::Error::duplicate_field("boundingBox"));
                            }
                            bounding_box__ = map_.next_value()?;
                        }
                        GeneratedField::ColorR => {
                            if color_r__.is_some() {
                                return Err(serde::de::Error::duplicate_field("colorR"));
                            }
                            color_r__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::ColorG => {
                            if color_g__.is_some() {
                                return Err(serde::de::Error::duplicate_field("colorG"));
                            }
                            color_g__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::ColorB => {
                            if color_b__.is_some() {
                                return Err(serde::de::Error::duplicate_field("colorB"));
                            }
                            color_b__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::ColorName => {
                            if color_name__.is_some() {
                                return Err(serde::de::Error::duplicate_field("colorName"));
                            }
                            color_name__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ObservationCount => {
                            if observation_count__.is_some() {
                                return Err(serde::de::Error::duplicate_field("observationCount"));
                            }
                            observation_count__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::ClosestViewM => {
                            if closest_view_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("closestViewM"));
                            }
                            closest_view_m__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::RegionId => {
                            if region_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("regionId"));
                            }
                            region_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::RoomId => {
                            if room_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("roomId"));
                            }
                            room_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(ObjectNode {
                    id: id__.unwrap_or_default(),
                    label: label__.unwrap_or_default(),
                    centroid: centroid__,
                    bounding_box: bounding_box__,
                    color_r: color_r__.unwrap_or_default(),
                    color_g: color_g__.unwrap_or_default(),
                    color_b: color_b__.unwrap_or_default(),
                    color_name: color_name__.unwrap_or_default(),
                    observation_count: observation_count__.unwrap_or_default(),
                    closest_view_m: closest_view_m__.unwrap_or_default(),
                    region_id: region_id__.unwrap_or_default(),
                    room_id: room_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ObjectNode", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for OccupancyGrid {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.cell_size_m != 0. {
            len += 1;
        }
        if self.origin.is_some() {
            len += 1;
        }
        if self.width != 0 {
            len += 1;
        }
        if self.height != 0 {
            len += 1;
        }
        if !self.cells.is_empty() {
            len += 1;
        }
        if !self.navigable.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.OccupancyGrid", len)?;
        if self.cell_size_m != 0. {
            struct_ser.serialize_field("cellSizeM", &self.cell_size_m)?;
        }
        if let Some(v) = self.origin.as_ref() {
            struct_ser.serialize_field("origin", v)?;
        }
        if self.width != 0 {
            struct_ser.serialize_field("width", &self.width)?;
        }
        if self.height != 0 {
            struct_ser.serialize_field("height", &self.height)?;
        }
        if !self.cells.is_empty() {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("cells", pbjson::private::base64::encode(&self.cells).as_str())?;
        }
        if !self.navigable.is_empty() {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("navigable", pbjson::private::base64::encode(&self.navigable).as_str())?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for OccupancyGrid {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "cell_size_m",
            "cellSizeM",
            "origin",
            "width",
            "height",
            "cells",
            "navigable",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            CellSizeM,
            Origin,
            Width,
            Height,
            Cells,
            Navigable,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "cellSizeM" | "cell_size_m" => Ok(GeneratedField::CellSizeM),
                            "origin" => Ok(GeneratedField::Origin),
                            "width" => Ok(GeneratedField::Width),
                            "height" => Ok(GeneratedField::Height),
                            "cells" => Ok(GeneratedField::Cells),
                            "navigable" => Ok(GeneratedField::Navigable),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = OccupancyGrid;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.OccupancyGrid")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<OccupancyGrid, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut cell_size_m__ = None;
                let mut origin__ = None;
                let mut width__ = None;
                let mut height__ = None;
                let mut cells__ = None;
                let mut navigable__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::CellSizeM => {
                            if cell_size_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("cellSizeM"));
                            }
                            cell_size_m__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Origin => {
                            if origin__.is_some() {
                                return Err(serde::de::Error::duplicate_field("origin"));
                            }
                            origin__ = map_.next_value()?;
                        }
                        GeneratedField::Width => {
                            if width__.is_some() {
                                return Err(serde::de::Error::duplicate_field("width"));
                            }
                            width__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Height => {
                            if height__.is_some() {
                                return Err(serde::de::Error::duplicate_field("height"));
                            }
                            height__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Cells => {
                            if cells__.is_some() {
                                return Err(serde::de::Error::duplicate_field("cells"));
                            }
                            cells__ = 
                                Some(map_.next_value::<::pbjson::private::BytesDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Navigable => {
                            if navigable__.is_some() {
                                return Err(serde::de::Error::duplicate_field("navigable"));
                            }
                            navigable__ = 
                                Some(map_.next_value::<::pbjson::private::BytesDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(OccupancyGrid {
                    cell_size_m: cell_size_m__.unwrap_or_default(),
                    origin: origin__,
                    width: width__.unwrap_or_default(),
                    height: height__.unwrap_or_default(),
                    cells: cells__.unwrap_or_default(),
                    navigable: navigable__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.OccupancyGrid", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for PathStatus {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        let variant = match self {
            Self::Unspecified => "PATH_STATUS_UNSPECIFIED",
            Self::Found => "PATH_STATUS_FOUND",
            Self::Unreachable => "PATH_STATUS_UNREACHABLE",
            Self::InView => "PATH_STATUS_IN_VIEW",
        };
        serializer.serialize_str(variant)
    }
}
impl<'de> serde::Deserialize<'de> for PathStatus {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "PATH_STATUS_UNSPECIFIED",
            "PATH_STATUS_FOUND",
            "PATH_STATUS_UNREACHABLE",
            "PATH_STATUS_IN_VIEW",
        ];

        struct GeneratedVisitor;

        impl serde::de::Visitor<'_> for GeneratedVisitor {
            type Value = PathStatus;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(formatter, "expected one of: {:?}", &FIELDS)
            }

            fn visit_i64<E>(self, v: i64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Signed(v), &self)
                    })
            }

            fn visit_u64<E>(self, v: u64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Unsigned(v), &self)
                    })
            }

            fn visit_str<E>(self, value: &str) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                match value {
                    "PATH_STATUS_UNSPECIFIED" => Ok(PathStatus::Unspecified),
                    "PATH_STATUS_FOUND" => Ok(PathStatus::Found),
                    "PATH_STATUS_UNREACHABLE" => Ok(PathStatus::Unreachable),
                    "PATH_STATUS_IN_VIEW" => Ok(PathStatus::InView),
                    _ => Err(serde::de::Error::unknown_variant(value, FIELDS)),
                }
            }
        }
        deserializer.deserialize_any(GeneratedVisitor)
    }
}
impl serde::Serialize for PlanPathRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        if self.target.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.PlanPathRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        if let Some(v) = self.target.as_ref() {
            match v {
                plan_path_request::Target::NodeId(v) => {
                    struct_ser.serialize_field("nodeId", v)?;
                }
                plan_path_request::Target::Point(v) => {
                    struct_ser.serialize_field("point", v)?;
                }
            }
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for PlanPathRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
            "node_id",
            "nodeId",
            "point",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
            NodeId,
            Point,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            "nodeId" | "node_id" => Ok(GeneratedField::NodeId),
                            "point" => Ok(GeneratedField::Point),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = PlanPathRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.PlanPathRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<PlanPathRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                let mut target__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::NodeId => {
                            if target__.is_some() {
                                return Err(serde::de::Error::duplicate_field("nodeId"));
                            }
                            target__ = map_.next_value::<::std::option::Option<_>>()?.map(plan_path_request::Target::NodeId);
                        }
                        GeneratedField::Point => {
                            if target__.is_some() {
                                return Err(serde::de::Error::duplicate_field("point"));
                            }
                            target__ = map_.next_value::<::std::option::Option<_>>()?.map(plan_path_request::Target::Point)
;
                        }
                    }
                }
                Ok(PlanPathRequest {
                    session_id: session_id__.unwrap_or_default(),
                    target: target__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.PlanPathRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for PlanPathResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.status != 0 {
            len += 1;
        }
        if !self.poses.is_empty() {
            len += 1;
        }
        if self.length_m != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.PlanPathResponse", len)?;
        if self.status != 0 {
            let v = PathStatus::try_from(self.status)
                .map_err(|_| serde::ser::Error::custom(format!("Invalid variant {}", self.status)))?;
            struct_ser.serialize_field("status", &v)?;
        }
        if !self.poses.is_empty() {
            struct_ser.serialize_field("poses", &self.poses)?;
        }
        if self.length_m != 0. {
            struct_ser.serialize_field("lengthM", &self.length_m)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for PlanPathResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "status",
            "poses",
            "length_m",
            "lengthM",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Status,
            Poses,
            LengthM,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "status" => Ok(GeneratedField::Status),
                            "poses" => Ok(GeneratedField::Poses),
                            "lengthM" | "length_m" => Ok(GeneratedField::LengthM),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = PlanPathResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.PlanPathResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<PlanPathResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut status__ = None;
                let mut poses__ = None;
                let mut length_m__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Status => {
                            if status__.is_some() {
                                return Err(serde::de::Error::duplicate_field("status"));
                            }
                            status__ = Some(map_.next_value::<PathStatus>()? as i32);
                        }
                        GeneratedField::Poses => {
                            if poses__.is_some() {
                                return Err(serde::de::Error::duplicate_field("poses"));
                            }
                            poses__ = Some(map_.next_value()?);
                        }
                        GeneratedField::LengthM => {
                            if length_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("lengthM"));
                            }
                            length_m__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(PlanPathResponse {
                    status: status__.unwrap_or_default(),
                    poses: poses__.unwrap_or_default(),
                    length_m: length_m__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.PlanPathResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for PlanRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.question.is_empty() {
            len += 1;
        }
        if !self.choices.is_empty() {
            len += 1;
        }
        if self.scene_graph.is_some() {
            len += 1;
        }
        if !self.scene_graph_prompt.is_empty() {
            len += 1;
        }
        if !self.images.is_empty() {
            len += 1;
        }
        if !self.history.is_empty() {
            len += 1;
        }
        if self.step != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.PlanRequest", len)?;
        if !self.question.is_empty() {
            struct_ser.serialize_field("question", &self.question)?;
        }
        if !self.choices.is_empty() {
            struct_ser.serialize_field("choices", &self.choices)?;
        }
        if let Some(v) = self.scene_graph.as_ref() {
            struct_ser.serialize_field("sceneGraph", v)?;
        }
        if !self.scene_graph_prompt.is_empty() {
            struct_ser.serialize_field("sceneGraphPrompt", &self.scene_graph_prompt)?;
        }
        if !self.images.is_empty() {
            struct_ser.serialize_field("images", &self.images)?;
        }
        if !self.history.is_empty() {
            struct_ser.serialize_field("history", &self.history)?;
        }
        if self.step != 0 {
            struct_ser.serialize_field("step", &self.step)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for PlanRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "question",
            "choices",
            "scene_graph",
            "sceneGraph",
            "scene_graph_prompt",
            "sceneGraphPrompt",
            "images",
            "history",
            "step",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Question,
            Choices,
            SceneGraph,
            SceneGraphPrompt,
            Images,
            History,
            Step,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "question" => Ok(GeneratedField::Question),
                            "choices" => Ok(GeneratedField::Choices),
                            "sceneGraph" | "scene_graph" => Ok(GeneratedField::SceneGraph),
                            "sceneGraphPrompt" | "scene_graph_prompt" => Ok(GeneratedField::SceneGraphPrompt),
                            "images" => Ok(GeneratedField::Images),
                            "history" => Ok(GeneratedField::History),
                            "step" => Ok(GeneratedField::Step),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = PlanRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.PlanRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<PlanRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut question__ = None;
                let mut choices__ = None;
                let mut scene_graph__ = None;
                let mut scene_graph_prompt__ = None;
                let mut images__ = None;
                let mut history__ = None;
                let mut step__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Question => {
                            if question__.is_some() {
                                return Err(serde::de::Error::duplicate_field("question"));
                            }
                            question__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Choices => {
                            if choices__.is_some() {
                                return Err(serde::de::Error::duplicate_field("choices"));
                            }
                            choices__ = Some(map_.next_value()?);
                        }
                        GeneratedField::SceneGraph => {
                            if scene_graph__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sceneGraph"));
                            }
                            scene_graph__ = map_.next_value()?;
                        }
                        GeneratedField::SceneGraphPrompt => {
                            if scene_graph_prompt__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sceneGraphPrompt"));
                            }
                            scene_graph_prompt__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Images => {
                            if images__.is_some() {
                                return Err(serde::de::Error::duplicate_field("images"));
                            }
                            images__ = Some(map_.next_value()?);
                        }
                        GeneratedField::History => {
                            if history__.is_some() {
                                return Err(serde::de::Error::duplicate_field("history"));
                            }
                            history__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Step => {
                            if step__.is_some() {
                                return Err(serde::de::Error::duplicate_field("step"));
                            }
                            step__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(PlanRequest {
                    question: question__.unwrap_or_default(),
                    choices: choices__.unwrap_or_default(),
                    scene_graph: scene_graph__,
                    scene_graph_prompt: scene_graph_prompt__.unwrap_or_default(),
                    images: images__.unwrap_or_default(),
                    history: history__.unwrap_or_default(),
                    step: step__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.PlanRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for PlanResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.decision.is_some() {
            len += 1;
        }
        if self.usage.is_some() {
            len += 1;
        }
        if !self.raw_response.is_empty() {
            len += 1;
        }
        if !self.prompt.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.PlanResponse", len)?;
        if let Some(v) = self.decision.as_ref() {
            struct_ser.serialize_field("decision", v)?;
        }
        if let Some(v) = self.usage.as_ref() {
            struct_ser.serialize_field("usage", v)?;
        }
        if !self.raw_response.is_empty() {
            struct_ser.serialize_field("rawResponse", &self.raw_response)?;
        }
        if !self.prompt.is_empty() {
            struct_ser.serialize_field("prompt", &self.prompt)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for PlanResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "decision",
            "usage",
            "raw_response",
            "rawResponse",
            "prompt",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Decision,
            Usage,
            RawResponse,
            Prompt,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "decision" => Ok(GeneratedField::Decision),
                            "usage" => Ok(GeneratedField::Usage),
                            "rawResponse" | "raw_response" => Ok(GeneratedField::RawResponse),
                            "prompt" => Ok(GeneratedField::Prompt),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = PlanResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.PlanResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<PlanResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut decision__ = None;
                let mut usage__ = None;
                let mut raw_response__ = None;
                let mut prompt__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Decision => {
                            if decision__.is_some() {
                                return Err(serde::de::Error::duplicate_field("decision"));
                            }
                            decision__ = map_.next_value()?;
                        }
                        GeneratedField::Usage => {
                            if usage__.is_some() {
                                return Err(serde::de::Error::duplicate_field("usage"));
                            }
                            usage__ = map_.next_value()?;
                        }
                        GeneratedField::RawResponse => {
                            if raw_response__.is_some() {
                                return Err(serde::de::Error::duplicate_field("rawResponse"));
                            }
                            raw_response__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Prompt => {
                            if prompt__.is_some() {
                                return Err(serde::de::Error::duplicate_field("prompt"));
                            }
                            prompt__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(PlanResponse {
                    decision: decision__,
                    usage: usage__,
                    raw_response: raw_response__.unwrap_or_default(),
                    prompt: prompt__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.PlanResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for PlannerDecided {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.step != 0 {
            len += 1;
        }
        if self.decision.is_some() {
            len += 1;
        }
        if self.usage.is_some() {
            len += 1;
        }
        if !self.agent_room_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.PlannerDecided", len)?;
        if self.step != 0 {
            struct_ser.serialize_field("step", &self.step)?;
        }
        if let Some(v) = self.decision.as_ref() {
            struct_ser.serialize_field("decision", v)?;
        }
        if let Some(v) = self.usage.as_ref() {
            struct_ser.serialize_field("usage", v)?;
        }
        if !self.agent_room_id.is_empty() {
            struct_ser.serialize_field("agentRoomId", &self.agent_room_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for PlannerDecided {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "step",
            "decision",
            "usage",
            "agent_room_id",
            "agentRoomId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Step,
            Decision,
            Usage,
            AgentRoomId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "step" => Ok(GeneratedField::Step),
                            "decision" => Ok(GeneratedField::Decision),
                            "usage" => Ok(GeneratedField::Usage),
                            "agentRoomId" | "agent_room_id" => Ok(GeneratedField::AgentRoomId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = PlannerDecided;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.PlannerDecided")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<PlannerDecided, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut step__ = None;
                let mut decision__ = None;
                let mut usage__ = None;
                let mut agent_room_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Step => {
                            if step__.is_some() {
                                return Err(serde::de::Error::duplicate_field("step"));
                            }
                            step__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Decision => {
                            if decision__.is_some() {
                                return Err(serde::de::Error::duplicate_field("decision"));
                            }
                            decision__ = map_.next_value()?;
                        }
                        GeneratedField::Usage => {
                            if usage__.is_some() {
                                return Err(serde::de::Error::duplicate_field("usage"));
                            }
                            usage__ = map_.next_value()?;
                        }
                        GeneratedField::AgentRoomId => {
                            if agent_room_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("agentRoomId"));
                            }
                            agent_room_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(PlannerDecided {
                    step: step__.unwrap_or_default(),
                    decision: decision__,
                    usage: usage__,
                    agent_room_id: agent_room_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.PlannerDecided", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for PlannerDecision {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.answer.is_empty() {
            len += 1;
        }
        if !self.explanation_answer.is_empty() {
            len += 1;
        }
        if self.confidence_level != 0. {
            len += 1;
        }
        if self.is_confident {
            len += 1;
        }
        if !self.explanation_confidence.is_empty() {
            len += 1;
        }
        if !self.steps.is_empty() {
            len += 1;
        }
        if !self.image_description.is_empty() {
            len += 1;
        }
        if !self.scene_graph_description.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.PlannerDecision", len)?;
        if !self.answer.is_empty() {
            struct_ser.serialize_field("answer", &self.answer)?;
        }
        if !self.explanation_answer.is_empty() {
            struct_ser.serialize_field("explanationAnswer", &self.explanation_answer)?;
        }
        if self.confidence_level != 0. {
            struct_ser.serialize_field("confidenceLevel", &self.confidence_level)?;
        }
        if self.is_confident {
            struct_ser.serialize_field("isConfident", &self.is_confident)?;
        }
        if !self.explanation_confidence.is_empty() {
            struct_ser.serialize_field("explanationConfidence", &self.explanation_confidence)?;
        }
        if !self.steps.is_empty() {
            struct_ser.serialize_field("steps", &self.steps)?;
        }
        if !self.image_description.is_empty() {
            struct_ser.serialize_field("imageDescription", &self.image_description)?;
        }
        if !self.scene_graph_description.is_empty() {
            struct_ser.serialize_field("sceneGraphDescription", &self.scene_graph_description)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for PlannerDecision {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "answer",
            "explanation_answer",
            "explanationAnswer",
            "confidence_level",
            "confidenceLevel",
            "is_confident",
            "isConfident",
            "explanation_confidence",
            "explanationConfidence",
            "steps",
            "image_description",
            "imageDescription",
            "scene_graph_description",
            "sceneGraphDescription",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Answer,
            ExplanationAnswer,
            ConfidenceLevel,
            IsConfident,
            ExplanationConfidence,
            Steps,
            ImageDescription,
            SceneGraphDescription,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "answer" => Ok(GeneratedField::Answer),
                            "explanationAnswer" | "explanation_answer" => Ok(GeneratedField::ExplanationAnswer),
                            "confidenceLevel" | "confidence_level" => Ok(GeneratedField::ConfidenceLevel),
                            "isConfident" | "is_confident" => Ok(GeneratedField::IsConfident),
                            "explanationConfidence" | "explanation_confidence" => Ok(GeneratedField::ExplanationConfidence),
                            "steps" => Ok(GeneratedField::Steps),
                            "imageDescription" | "image_description" => Ok(GeneratedField::ImageDescription),
                            "sceneGraphDescription" | "scene_graph_description" => Ok(GeneratedField::SceneGraphDescription),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = PlannerDecision;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.PlannerDecision")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<PlannerDecision, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut answer__ = None;
                let mut explanation_answer__ = None;
                let mut confidence_level__ = None;
                let mut is_confident__ = None;
                let mut explanation_confidence__ = None;
                let mut steps__ = None;
                let mut image_description__ = None;
                let mut scene_graph_description__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Answer => {
                            if answer__.is_some() {
                                return Err(serde::de::Error::duplicate_field("answer"));
                            }
                            answer__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ExplanationAnswer => {
                            if explanation_answer__.is_some() {
                                return Err(serde::de::Error::duplicate_field("explanationAnswer"));
                            }
                            explanation_answer__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ConfidenceLevel => {
                            if confidence_level__.is_some() {
                                return Err(serde::de::Error::duplicate_field("confidenceLevel"));
                            }
                            confidence_level__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::IsConfident => {
                            if is_confident__.is_some() {
                                return Err(serde::de::Error::duplicate_field("isConfident"));
                            }
                            is_confident__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ExplanationConfidence => {
                            if explanation_confidence__.is_some() {
                                return Err(serde::de::Error::duplicate_field("explanationConfidence"));
                            }
                            explanation_confidence__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Steps => {
                            if steps__.is_some() {
                                return Err(serde::de::Error::duplicate_field("steps"));
                            }
                            steps__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ImageDescription => {
                            if image_description__.is_some() {
                                return Err(serde::de::Error::duplicate_field("imageDescription"));
                            }
                            image_description__ = Some(map_.next_value()?);
                        }
                        GeneratedField::SceneGraphDescription => {
                            if scene_graph_description__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sceneGraphDescription"));
                            }
                            scene_graph_description__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(PlannerDecision {
                    answer: answer__.unwrap_or_default(),
                    explanation_answer: explanation_answer__.unwrap_or_default(),
                    confidence_level: confidence_level__.unwrap_or_default(),
                    is_confident: is_confident__.unwrap_or_default(),
                    explanation_confidence: explanation_confidence__.unwrap_or_default(),
                    steps: steps__.unwrap_or_default(),
                    image_description: image_description__.unwrap_or_default(),
                    scene_graph_description: scene_graph_description__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.PlannerDecision", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for PlannerStep {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.step.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.PlannerStep", len)?;
        if let Some(v) = self.step.as_ref() {
            match v {
                planner_step::Step::GotoObject(v) => {
                    struct_ser.serialize_field("gotoObject", v)?;
                }
                planner_step::Step::GotoFrontier(v) => {
                    struct_ser.serialize_field("gotoFrontier", v)?;
                }
            }
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for PlannerStep {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "goto_object",
            "gotoObject",
            "goto_frontier",
            "gotoFrontier",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            GotoObject,
            GotoFrontier,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "gotoObject" | "goto_object" => Ok(GeneratedField::GotoObject),
                            "gotoFrontier" | "goto_frontier" => Ok(GeneratedField::GotoFrontier),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = PlannerStep;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.PlannerStep")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<PlannerStep, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut step__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::GotoObject => {
                            if step__.is_some() {
                                return Err(serde::de::Error::duplicate_field("gotoObject"));
                            }
                            step__ = map_.next_value::<::std::option::Option<_>>()?.map(planner_step::Step::GotoObject)
;
                        }
                        GeneratedField::GotoFrontier => {
                            if step__.is_some() {
                                return Err(serde::de::Error::duplicate_field("gotoFrontier"));
                            }
                            step__ = map_.next_value::<::std::option::Option<_>>()?.map(planner_step::Step::GotoFrontier)
;
                        }
                    }
                }
                Ok(PlannerStep {
                    step: step__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.PlannerStep", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for Pose {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.translation.is_some() {
            len += 1;
        }
        if self.rotation.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.Pose", len)?;
        if let Some(v) = self.translation.as_ref() {
            struct_ser.serialize_field("translation", v)?;
        }
        if let Some(v) = self.rotation.as_ref() {
            struct_ser.serialize_field("rotation", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for Pose {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "translation",
            "rotation",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Translation,
            Rotation,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "translation" => Ok(GeneratedField::Translation),
                            "rotation" => Ok(GeneratedField::Rotation),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = Pose;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.Pose")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<Pose, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut translation__ = None;
                let mut rotation__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Translation => {
                            if translation__.is_some() {
                                return Err(serde::de::Error::duplicate_field("translation"));
                            }
                            translation__ = map_.next_value()?;
                        }
                        GeneratedField::Rotation => {
                            if rotation__.is_some() {
                                return Err(serde::de::Error::duplicate_field("rotation"));
                            }
                            rotation__ = map_.next_value()?;
                        }
                    }
                }
                Ok(Pose {
                    translation: translation__,
                    rotation: rotation__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.Pose", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for Pose2D {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.x != 0. {
            len += 1;
        }
        if self.y != 0. {
            len += 1;
        }
        if self.yaw_rad != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.Pose2D", len)?;
        if self.x != 0. {
            struct_ser.serialize_field("x", &self.x)?;
        }
        if self.y != 0. {
            struct_ser.serialize_field("y", &self.y)?;
        }
        if self.yaw_rad != 0. {
            struct_ser.serialize_field("yawRad", &self.yaw_rad)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for Pose2D {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "x",
            "y",
            "yaw_rad",
            "yawRad",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            X,
            Y,
            YawRad,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "x" => Ok(GeneratedField::X),
                            "y" => Ok(GeneratedField::Y),
                            "yawRad" | "yaw_rad" => Ok(GeneratedField::YawRad),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = Pose2D;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.Pose2D")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<Pose2D, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut x__ = None;
                let mut y__ = None;
                let mut yaw_rad__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::X => {
                            if x__.is_some() {
                                return Err(serde::de::Error::duplicate_field("x"));
                            }
                            x__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Y => {
                            if y__.is_some() {
                                return Err(serde::de::Error::duplicate_field("y"));
                            }
                            y__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::YawRad => {
                            if yaw_rad__.is_some() {
                                return Err(serde::de::Error::duplicate_field("yawRad"));
                            }
                            yaw_rad__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(Pose2D {
                    x: x__.unwrap_or_default(),
                    y: y__.unwrap_or_default(),
                    yaw_rad: yaw_rad__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.Pose2D", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for Quaternion {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.w != 0. {
            len += 1;
        }
        if self.x != 0. {
            len += 1;
        }
        if self.y != 0. {
            len += 1;
        }
        if self.z != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.Quaternion", len)?;
        if self.w != 0. {
            struct_ser.serialize_field("w", &self.w)?;
        }
        if self.x != 0. {
            struct_ser.serialize_field("x", &self.x)?;
        }
        if self.y != 0. {
            struct_ser.serialize_field("y", &self.y)?;
        }
        if self.z != 0. {
            struct_ser.serialize_field("z", &self.z)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for Quaternion {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "w",
            "x",
            "y",
            "z",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            W,
            X,
            Y,
            Z,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "w" => Ok(GeneratedField::W),
                            "x" => Ok(GeneratedField::X),
                            "y" => Ok(GeneratedField::Y),
                            "z" => Ok(GeneratedField::Z),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = Quaternion;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.Quaternion")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<Quaternion, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut w__ = None;
                let mut x__ = None;
                let mut y__ = None;
                let mut z__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::W => {
                            if w__.is_some() {
                                return Err(serde::de::Error::duplicate_field("w"));
                            }
                            w__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::X => {
                            if x__.is_some() {
                                return Err(serde::de::Error::duplicate_field("x"));
                            }
                            x__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Y => {
                            if y__.is_some() {
                                return Err(serde::de::Error::duplicate_field("y"));
                            }
                            y__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Z => {
                            if z__.is_some() {
                                return Err(serde::de::Error::duplicate_field("z"));
                            }
                            z__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(Quaternion {
                    w: w__.unwrap_or_default(),
                    x: x__.unwrap_or_default(),
                    y: y__.unwrap_or_default(),
                    z: z__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.Quaternion", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for RegionNode {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.id.is_empty() {
            len += 1;
        }
        if self.position.is_some() {
            len += 1;
        }
        if self.clearance_m != 0. {
            len += 1;
        }
        if !self.room_id.is_empty() {
            len += 1;
        }
        if !self.neighbour_ids.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.RegionNode", len)?;
        if !self.id.is_empty() {
            struct_ser.serialize_field("id", &self.id)?;
        }
        if let Some(v) = self.position.as_ref() {
            struct_ser.serialize_field("position", v)?;
        }
        if self.clearance_m != 0. {
            struct_ser.serialize_field("clearanceM", &self.clearance_m)?;
        }
        if !self.room_id.is_empty() {
            struct_ser.serialize_field("roomId", &self.room_id)?;
        }
        if !self.neighbour_ids.is_empty() {
            struct_ser.serialize_field("neighbourIds", &self.neighbour_ids)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for RegionNode {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "id",
            "position",
            "clearance_m",
            "clearanceM",
            "room_id",
            "roomId",
            "neighbour_ids",
            "neighbourIds",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Id,
            Position,
            ClearanceM,
            RoomId,
            NeighbourIds,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "id" => Ok(GeneratedField::Id),
                            "position" => Ok(GeneratedField::Position),
                            "clearanceM" | "clearance_m" => Ok(GeneratedField::ClearanceM),
                            "roomId" | "room_id" => Ok(GeneratedField::RoomId),
                            "neighbourIds" | "neighbour_ids" => Ok(GeneratedField::NeighbourIds),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = RegionNode;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.RegionNode")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<RegionNode, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut id__ = None;
                let mut position__ = None;
                let mut clearance_m__ = None;
                let mut room_id__ = None;
                let mut neighbour_ids__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Id => {
                            if id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("id"));
                            }
                            id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Position => {
                            if position__.is_some() {
                                return Err(serde::de::Error::duplicate_field("position"));
                            }
                            position__ = map_.next_value()?;
                        }
                        GeneratedField::ClearanceM => {
                            if clearance_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("clearanceM"));
                            }
                            clearance_m__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::RoomId => {
                            if room_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("roomId"));
                            }
                            room_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::NeighbourIds => {
                            if neighbour_ids__.is_some() {
                                return Err(serde::de::Error::duplicate_field("neighbourIds"));
                            }
                            neighbour_ids__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(RegionNode {
                    id: id__.unwrap_or_default(),
                    position: position__,
                    clearance_m: clearance_m__.unwrap_or_default(),
                    room_id: room_id__.unwrap_or_default(),
                    neighbour_ids: neighbour_ids__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.RegionNode", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for RenderTopDownRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        if self.pixels_per_m != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.RenderTopDownRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        if self.pixels_per_m != 0. {
            struct_ser.serialize_field("pixelsPerM", &self.pixels_per_m)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for RenderTopDownRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
            "pixels_per_m",
            "pixelsPerM",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
            PixelsPerM,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            "pixelsPerM" | "pixels_per_m" => Ok(GeneratedField::PixelsPerM),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = RenderTopDownRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.RenderTopDownRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<RenderTopDownRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                let mut pixels_per_m__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::PixelsPerM => {
                            if pixels_per_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("pixelsPerM"));
                            }
                            pixels_per_m__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(RenderTopDownRequest {
                    session_id: session_id__.unwrap_or_default(),
                    pixels_per_m: pixels_per_m__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.RenderTopDownRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for RenderTopDownResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.image.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.RenderTopDownResponse", len)?;
        if let Some(v) = self.image.as_ref() {
            struct_ser.serialize_field("image", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for RenderTopDownResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "image",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Image,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "image" => Ok(GeneratedField::Image),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = RenderTopDownResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.RenderTopDownResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<RenderTopDownResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut image__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Image => {
                            if image__.is_some() {
                                return Err(serde::de::Error::duplicate_field("image"));
                            }
                            image__ = map_.next_value()?;
                        }
                    }
                }
                Ok(RenderTopDownResponse {
                    image: image__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.RenderTopDownResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ResetRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.scene.is_some() {
            len += 1;
        }
        if self.start_pose.is_some() {
            len += 1;
        }
        if self.look_around_frames != 0 {
            len += 1;
        }
        if !self.session_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ResetRequest", len)?;
        if let Some(v) = self.scene.as_ref() {
            struct_ser.serialize_field("scene", v)?;
        }
        if let Some(v) = self.start_pose.as_ref() {
            struct_ser.serialize_field("startPose", v)?;
        }
        if self.look_around_frames != 0 {
            struct_ser.serialize_field("lookAroundFrames", &self.look_around_frames)?;
        }
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ResetRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "scene",
            "start_pose",
            "startPose",
            "look_around_frames",
            "lookAroundFrames",
            "session_id",
            "sessionId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Scene,
            StartPose,
            LookAroundFrames,
            SessionId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "scene" => Ok(GeneratedField::Scene),
                            "startPose" | "start_pose" => Ok(GeneratedField::StartPose),
                            "lookAroundFrames" | "look_around_frames" => Ok(GeneratedField::LookAroundFrames),
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ResetRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ResetRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ResetRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut scene__ = None;
                let mut start_pose__ = None;
                let mut look_around_frames__ = None;
                let mut session_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Scene => {
                            if scene__.is_some() {
                                return Err(serde::de::Error::duplicate_field("scene"));
                            }
                            scene__ = map_.next_value()?;
                        }
                        GeneratedField::StartPose => {
                            if start_pose__.is_some() {
                                return Err(serde::de::Error::duplicate_field("startPose"));
                            }
                            start_pose__ = map_.next_value()?;
                        }
                        GeneratedField::LookAroundFrames => {
                            if look_around_frames__.is_some() {
                                return Err(serde::de::Error::duplicate_field("lookAroundFrames"));
                            }
                            look_around_frames__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(ResetRequest {
                    scene: scene__,
                    start_pose: start_pose__,
                    look_around_frames: look_around_frames__.unwrap_or_default(),
                    session_id: session_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ResetRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ResetResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        if self.frame.is_some() {
            len += 1;
        }
        if self.floor_z_m.is_some() {
            len += 1;
        }
        if !self.start_source.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ResetResponse", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        if let Some(v) = self.frame.as_ref() {
            struct_ser.serialize_field("frame", v)?;
        }
        if let Some(v) = self.floor_z_m.as_ref() {
            struct_ser.serialize_field("floorZM", v)?;
        }
        if !self.start_source.is_empty() {
            struct_ser.serialize_field("startSource", &self.start_source)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ResetResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
            "frame",
            "floor_z_m",
            "floorZM",
            "start_source",
            "startSource",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
            Frame,
            FloorZM,
            StartSource,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            "frame" => Ok(GeneratedField::Frame),
                            "floorZM" | "floor_z_m" => Ok(GeneratedField::FloorZM),
                            "startSource" | "start_source" => Ok(GeneratedField::StartSource),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ResetResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ResetResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ResetResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                let mut frame__ = None;
                let mut floor_z_m__ = None;
                let mut start_source__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Frame => {
                            if frame__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frame"));
                            }
                            frame__ = map_.next_value()?;
                        }
                        GeneratedField::FloorZM => {
                            if floor_z_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("floorZM"));
                            }
                            floor_z_m__ = 
                                map_.next_value::<::std::option::Option<::pbjson::private::NumberDeserialize<_>>>()?.map(|x| x.0)
                            ;
                        }
                        GeneratedField::StartSource => {
                            if start_source__.is_some() {
                                return Err(serde::de::Error::duplicate_field("startSource"));
                            }
                            start_source__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(ResetResponse {
                    session_id: session_id__.unwrap_or_default(),
                    frame: frame__,
                    floor_z_m: floor_z_m__,
                    start_source: start_source__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ResetResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for RgbImage {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.width != 0 {
            len += 1;
        }
        if self.height != 0 {
            len += 1;
        }
        if !self.data.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.RgbImage", len)?;
        if self.width != 0 {
            struct_ser.serialize_field("width", &self.width)?;
        }
        if self.height != 0 {
            struct_ser.serialize_field("height", &self.height)?;
        }
        if !self.data.is_empty() {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("data", pbjson::private::base64::encode(&self.data).as_str())?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for RgbImage {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "width",
            "height",
            "data",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Width,
            Height,
            Data,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "width" => Ok(GeneratedField::Width),
                            "height" => Ok(GeneratedField::Height),
                            "data" => Ok(GeneratedField::Data),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = RgbImage;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.RgbImage")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<RgbImage, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut width__ = None;
                let mut height__ = None;
                let mut data__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Width => {
                            if width__.is_some() {
                                return Err(serde::de::Error::duplicate_field("width"));
                            }
                            width__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Height => {
                            if height__.is_some() {
                                return Err(serde::de::Error::duplicate_field("height"));
                            }
                            height__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Data => {
                            if data__.is_some() {
                                return Err(serde::de::Error::duplicate_field("data"));
                            }
                            data__ = 
                                Some(map_.next_value::<::pbjson::private::BytesDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(RgbImage {
                    width: width__.unwrap_or_default(),
                    height: height__.unwrap_or_default(),
                    data: data__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.RgbImage", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for RoomLabel {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.room_id.is_empty() {
            len += 1;
        }
        if !self.label.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.RoomLabel", len)?;
        if !self.room_id.is_empty() {
            struct_ser.serialize_field("roomId", &self.room_id)?;
        }
        if !self.label.is_empty() {
            struct_ser.serialize_field("label", &self.label)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for RoomLabel {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "room_id",
            "roomId",
            "label",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            RoomId,
            Label,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "roomId" | "room_id" => Ok(GeneratedField::RoomId),
                            "label" => Ok(GeneratedField::Label),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = RoomLabel;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.RoomLabel")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<RoomLabel, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut room_id__ = None;
                let mut label__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::RoomId => {
                            if room_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("roomId"));
                            }
                            room_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Label => {
                            if label__.is_some() {
                                return Err(serde::de::Error::duplicate_field("label"));
                            }
                            label__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(RoomLabel {
                    room_id: room_id__.unwrap_or_default(),
                    label: label__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.RoomLabel", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for RoomNode {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.id.is_empty() {
            len += 1;
        }
        if !self.label.is_empty() {
            len += 1;
        }
        if self.centroid.is_some() {
            len += 1;
        }
        if !self.polygon.is_empty() {
            len += 1;
        }
        if !self.neighbour_ids.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.RoomNode", len)?;
        if !self.id.is_empty() {
            struct_ser.serialize_field("id", &self.id)?;
        }
        if !self.label.is_empty() {
            struct_ser.serialize_field("label", &self.label)?;
        }
        if let Some(v) = self.centroid.as_ref() {
            struct_ser.serialize_field("centroid", v)?;
        }
        if !self.polygon.is_empty() {
            struct_ser.serialize_field("polygon", &self.polygon)?;
        }
        if !self.neighbour_ids.is_empty() {
            struct_ser.serialize_field("neighbourIds", &self.neighbour_ids)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for RoomNode {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "id",
            "label",
            "centroid",
            "polygon",
            "neighbour_ids",
            "neighbourIds",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Id,
            Label,
            Centroid,
            Polygon,
            NeighbourIds,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "id" => Ok(GeneratedField::Id),
                            "label" => Ok(GeneratedField::Label),
                            "centroid" => Ok(GeneratedField::Centroid),
                            "polygon" => Ok(GeneratedField::Polygon),
                            "neighbourIds" | "neighbour_ids" => Ok(GeneratedField::NeighbourIds),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = RoomNode;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.RoomNode")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<RoomNode, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut id__ = None;
                let mut label__ = None;
                let mut centroid__ = None;
                let mut polygon__ = None;
                let mut neighbour_ids__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Id => {
                            if id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("id"));
                            }
                            id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Label => {
                            if label__.is_some() {
                                return Err(serde::de::Error::duplicate_field("label"));
                            }
                            label__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Centroid => {
                            if centroid__.is_some() {
                                return Err(serde::de::Error::duplicate_field("centroid"));
                            }
                            centroid__ = map_.next_value()?;
                        }
                        GeneratedField::Polygon => {
                            if polygon__.is_some() {
                                return Err(serde::de::Error::duplicate_field("polygon"));
                            }
                            polygon__ = Some(map_.next_value()?);
                        }
                        GeneratedField::NeighbourIds => {
                            if neighbour_ids__.is_some() {
                                return Err(serde::de::Error::duplicate_field("neighbourIds"));
                            }
                            neighbour_ids__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(RoomNode {
                    id: id__.unwrap_or_default(),
                    label: label__.unwrap_or_default(),
                    centroid: centroid__,
                    polygon: polygon__.unwrap_or_default(),
                    neighbour_ids: neighbour_ids__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.RoomNode", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for RoomObjects {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.room_id.is_empty() {
            len += 1;
        }
        if !self.object_labels.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.RoomObjects", len)?;
        if !self.room_id.is_empty() {
            struct_ser.serialize_field("roomId", &self.room_id)?;
        }
        if !self.object_labels.is_empty() {
            struct_ser.serialize_field("objectLabels", &self.object_labels)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for RoomObjects {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "room_id",
            "roomId",
            "object_labels",
            "objectLabels",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            RoomId,
            ObjectLabels,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "roomId" | "room_id" => Ok(GeneratedField::RoomId),
                            "objectLabels" | "object_labels" => Ok(GeneratedField::ObjectLabels),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = RoomObjects;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.RoomObjects")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<RoomObjects, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut room_id__ = None;
                let mut object_labels__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::RoomId => {
                            if room_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("roomId"));
                            }
                            room_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::ObjectLabels => {
                            if object_labels__.is_some() {
                                return Err(serde::de::Error::duplicate_field("objectLabels"));
                            }
                            object_labels__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(RoomObjects {
                    room_id: room_id__.unwrap_or_default(),
                    object_labels: object_labels__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.RoomObjects", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for RunEpisodeRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.question.is_empty() {
            len += 1;
        }
        if !self.choices.is_empty() {
            len += 1;
        }
        if self.environment.is_some() {
            len += 1;
        }
        if self.overrides.is_some() {
            len += 1;
        }
        if !self.answer_key.is_empty() {
            len += 1;
        }
        if !self.episode_id.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.RunEpisodeRequest", len)?;
        if !self.question.is_empty() {
            struct_ser.serialize_field("question", &self.question)?;
        }
        if !self.choices.is_empty() {
            struct_ser.serialize_field("choices", &self.choices)?;
        }
        if let Some(v) = self.environment.as_ref() {
            struct_ser.serialize_field("environment", v)?;
        }
        if let Some(v) = self.overrides.as_ref() {
            struct_ser.serialize_field("overrides", v)?;
        }
        if !self.answer_key.is_empty() {
            struct_ser.serialize_field("answerKey", &self.answer_key)?;
        }
        if !self.episode_id.is_empty() {
            struct_ser.serialize_field("episodeId", &self.episode_id)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for RunEpisodeRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "question",
            "choices",
            "environment",
            "overrides",
            "answer_key",
            "answerKey",
            "episode_id",
            "episodeId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Question,
            Choices,
            Environment,
            Overrides,
            AnswerKey,
            EpisodeId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "question" => Ok(GeneratedField::Question),
                            "choices" => Ok(GeneratedField::Choices),
                            "environment" => Ok(GeneratedField::Environment),
                            "overrides" => Ok(GeneratedField::Overrides),
                            "answerKey" | "answer_key" => Ok(GeneratedField::AnswerKey),
                            "episodeId" | "episode_id" => Ok(GeneratedField::EpisodeId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = RunEpisodeRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.RunEpisodeRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<RunEpisodeRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut question__ = None;
                let mut choices__ = None;
                let mut environment__ = None;
                let mut overrides__ = None;
                let mut answer_key__ = None;
                let mut episode_id__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Question => {
                            if question__.is_some() {
                                return Err(serde::de::Error::duplicate_field("question"));
                            }
                            question__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Choices => {
                            if choices__.is_some() {
                                return Err(serde::de::Error::duplicate_field("choices"));
                            }
                            choices__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Environment => {
                            if environment__.is_some() {
                                return Err(serde::de::Error::duplicate_field("environment"));
                            }
                            environment__ = map_.next_value()?;
                        }
                        GeneratedField::Overrides => {
                            if overrides__.is_some() {
                                return Err(serde::de::Error::duplicate_field("overrides"));
                            }
                            overrides__ = map_.next_value()?;
                        }
                        GeneratedField::AnswerKey => {
                            if answer_key__.is_some() {
                                return Err(serde::de::Error::duplicate_field("answerKey"));
                            }
                            answer_key__ = Some(map_.next_value()?);
                        }
                        GeneratedField::EpisodeId => {
                            if episode_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("episodeId"));
                            }
                            episode_id__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(RunEpisodeRequest {
                    question: question__.unwrap_or_default(),
                    choices: choices__.unwrap_or_default(),
                    environment: environment__,
                    overrides: overrides__,
                    answer_key: answer_key__.unwrap_or_default(),
                    episode_id: episode_id__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.RunEpisodeRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for RunEpisodeResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.episode_id.is_empty() {
            len += 1;
        }
        if self.timestamp_ns != 0 {
            len += 1;
        }
        if self.event.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.RunEpisodeResponse", len)?;
        if !self.episode_id.is_empty() {
            struct_ser.serialize_field("episodeId", &self.episode_id)?;
        }
        if self.timestamp_ns != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("timestampNs", ToString::to_string(&self.timestamp_ns).as_str())?;
        }
        if let Some(v) = self.event.as_ref() {
            match v {
                run_episode_response::Event::StepStarted(v) => {
                    struct_ser.serialize_field("stepStarted", v)?;
                }
                run_episode_response::Event::MapUpdated(v) => {
                    struct_ser.serialize_field("mapUpdated", v)?;
                }
                run_episode_response::Event::PlannerDecided(v) => {
                    struct_ser.serialize_field("plannerDecided", v)?;
                }
                run_episode_response::Event::TrajectoryExecuted(v) => {
                    struct_ser.serialize_field("trajectoryExecuted", v)?;
                }
                run_episode_response::Event::Finished(v) => {
                    struct_ser.serialize_field("finished", v)?;
                }
                run_episode_response::Event::Failed(v) => {
                    struct_ser.serialize_field("failed", v)?;
                }
            }
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for RunEpisodeResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "episode_id",
            "episodeId",
            "timestamp_ns",
            "timestampNs",
            "step_started",
            "stepStarted",
            "map_updated",
            "mapUpdated",
            "planner_decided",
            "plannerDecided",
            "trajectory_executed",
            "trajectoryExecuted",
            "finished",
            "failed",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            EpisodeId,
            TimestampNs,
            StepStarted,
            MapUpdated,
            PlannerDecided,
            TrajectoryExecuted,
            Finished,
            Failed,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "episodeId" | "episode_id" => Ok(GeneratedField::EpisodeId),
                            "timestampNs" | "timestamp_ns" => Ok(GeneratedField::TimestampNs),
                            "stepStarted" | "step_started" => Ok(GeneratedField::StepStarted),
                            "mapUpdated" | "map_updated" => Ok(GeneratedField::MapUpdated),
                            "plannerDecided" | "planner_decided" => Ok(GeneratedField::PlannerDecided),
                            "trajectoryExecuted" | "trajectory_executed" => Ok(GeneratedField::TrajectoryExecuted),
                            "finished" => Ok(GeneratedField::Finished),
                            "failed" => Ok(GeneratedField::Failed),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = RunEpisodeResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.RunEpisodeResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<RunEpisodeResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut episode_id__ = None;
                let mut timestamp_ns__ = None;
                let mut event__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::EpisodeId => {
                            if episode_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("episodeId"));
                            }
                            episode_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::TimestampNs => {
                            if timestamp_ns__.is_some() {
                                return Err(serde::de::Error::duplicate_field("timestampNs"));
                            }
                            timestamp_ns__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::StepStarted => {
                            if event__.is_some() {
                                return Err(serde::de::Error::duplicate_field("stepStarted"));
                            }
                            event__ = map_.next_value::<::std::option::Option<_>>()?.map(run_episode_response::Event::StepStarted)
;
                        }
                        GeneratedField::MapUpdated => {
                            if event__.is_some() {
                                return Err(serde::de::Error::duplicate_field("mapUpdated"));
                            }
                            event__ = map_.next_value::<::std::option::Option<_>>()?.map(run_episode_response::Event::MapUpdated)
;
                        }
                        GeneratedField::PlannerDecided => {
                            if event__.is_some() {
                                return Err(serde::de::Error::duplicate_field("plannerDecided"));
                            }
                            event__ = map_.next_value::<::std::option::Option<_>>()?.map(run_episode_response::Event::PlannerDecided)
;
                        }
                        GeneratedField::TrajectoryExecuted => {
                            if event__.is_some() {
                                return Err(serde::de::Error::duplicate_field("trajectoryExecuted"));
                            }
                            event__ = map_.next_value::<::std::option::Option<_>>()?.map(run_episode_response::Event::TrajectoryExecuted)
;
                        }
                        GeneratedField::Finished => {
                            if event__.is_some() {
                                return Err(serde::de::Error::duplicate_field("finished"));
                            }
                            event__ = map_.next_value::<::std::option::Option<_>>()?.map(run_episode_response::Event::Finished)
;
                        }
                        GeneratedField::Failed => {
                            if event__.is_some() {
                                return Err(serde::de::Error::duplicate_field("failed"));
                            }
                            event__ = map_.next_value::<::std::option::Option<_>>()?.map(run_episode_response::Event::Failed)
;
                        }
                    }
                }
                Ok(RunEpisodeResponse {
                    episode_id: episode_id__.unwrap_or_default(),
                    timestamp_ns: timestamp_ns__.unwrap_or_default(),
                    event: event__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.RunEpisodeResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SceneGraph {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.version != 0 {
            len += 1;
        }
        if !self.objects.is_empty() {
            len += 1;
        }
        if !self.regions.is_empty() {
            len += 1;
        }
        if !self.frontiers.is_empty() {
            len += 1;
        }
        if !self.rooms.is_empty() {
            len += 1;
        }
        if self.building.is_some() {
            len += 1;
        }
        if self.agent.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SceneGraph", len)?;
        if self.version != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("version", ToString::to_string(&self.version).as_str())?;
        }
        if !self.objects.is_empty() {
            struct_ser.serialize_field("objects", &self.objects)?;
        }
        if !self.regions.is_empty() {
            struct_ser.serialize_field("regions", &self.regions)?;
        }
        if !self.frontiers.is_empty() {
            struct_ser.serialize_field("frontiers", &self.frontiers)?;
        }
        if !self.rooms.is_empty() {
            struct_ser.serialize_field("rooms", &self.rooms)?;
        }
        if let Some(v) = self.building.as_ref() {
            struct_ser.serialize_field("building", v)?;
        }
        if let Some(v) = self.agent.as_ref() {
            struct_ser.serialize_field("agent", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SceneGraph {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "version",
            "objects",
            "regions",
            "frontiers",
            "rooms",
            "building",
            "agent",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Version,
            Objects,
            Regions,
            Frontiers,
            Rooms,
            Building,
            Agent,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "version" => Ok(GeneratedField::Version),
                            "objects" => Ok(GeneratedField::Objects),
                            "regions" => Ok(GeneratedField::Regions),
                            "frontiers" => Ok(GeneratedField::Frontiers),
                            "rooms" => Ok(GeneratedField::Rooms),
                            "building" => Ok(GeneratedField::Building),
                            "agent" => Ok(GeneratedField::Agent),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SceneGraph;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SceneGraph")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SceneGraph, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut version__ = None;
                let mut objects__ = None;
                let mut regions__ = None;
                let mut frontiers__ = None;
                let mut rooms__ = None;
                let mut building__ = None;
                let mut agent__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Version => {
                            if version__.is_some() {
                                return Err(serde::de::Error::duplicate_field("version"));
                            }
                            version__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Objects => {
                            if objects__.is_some() {
                                return Err(serde::de::Error::duplicate_field("objects"));
                            }
                            objects__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Regions => {
                            if regions__.is_some() {
                                return Err(serde::de::Error::duplicate_field("regions"));
                            }
                            regions__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Frontiers => {
                            if frontiers__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frontiers"));
                            }
                            frontiers__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Rooms => {
                            if rooms__.is_some() {
                                return Err(serde::de::Error::duplicate_field("rooms"));
                            }
                            rooms__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Building => {
                            if building__.is_some() {
                                return Err(serde::de::Error::duplicate_field("building"));
                            }
                            building__ = map_.next_value()?;
                        }
                        GeneratedField::Agent => {
                            if agent__.is_some() {
                                return Err(serde::de::Error::duplicate_field("agent"));
                            }
                            agent__ = map_.next_value()?;
                        }
                    }
                }
                Ok(SceneGraph {
                    version: version__.unwrap_or_default(),
                    objects: objects__.unwrap_or_default(),
                    regions: regions__.unwrap_or_default(),
                    frontiers: frontiers__.unwrap_or_default(),
                    rooms: rooms__.unwrap_or_default(),
                    building: building__,
                    agent: agent__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SceneGraph", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SceneSpec {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.floor != 0 {
            len += 1;
        }
        if self.scene.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SceneSpec", len)?;
        if self.floor != 0 {
            struct_ser.serialize_field("floor", &self.floor)?;
        }
        if let Some(v) = self.scene.as_ref() {
            match v {
                scene_spec::Scene::HouseSeed(v) => {
                    #[allow(clippy::needless_borrow)]
                    #[allow(clippy::needless_borrows_for_generic_args)]
                    struct_ser.serialize_field("houseSeed", ToString::to_string(&v).as_str())?;
                }
                scene_spec::Scene::HouseJson(v) => {
                    struct_ser.serialize_field("houseJson", v)?;
                }
                scene_spec::Scene::SceneId(v) => {
                    struct_ser.serialize_field("sceneId", v)?;
                }
            }
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SceneSpec {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "floor",
            "house_seed",
            "houseSeed",
            "house_json",
            "houseJson",
            "scene_id",
            "sceneId",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Floor,
            HouseSeed,
            HouseJson,
            SceneId,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "floor" => Ok(GeneratedField::Floor),
                            "houseSeed" | "house_seed" => Ok(GeneratedField::HouseSeed),
                            "houseJson" | "house_json" => Ok(GeneratedField::HouseJson),
                            "sceneId" | "scene_id" => Ok(GeneratedField::SceneId),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SceneSpec;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SceneSpec")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SceneSpec, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut floor__ = None;
                let mut scene__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Floor => {
                            if floor__.is_some() {
                                return Err(serde::de::Error::duplicate_field("floor"));
                            }
                            floor__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::HouseSeed => {
                            if scene__.is_some() {
                                return Err(serde::de::Error::duplicate_field("houseSeed"));
                            }
                            scene__ = map_.next_value::<::std::option::Option<::pbjson::private::NumberDeserialize<_>>>()?.map(|x| scene_spec::Scene::HouseSeed(x.0));
                        }
                        GeneratedField::HouseJson => {
                            if scene__.is_some() {
                                return Err(serde::de::Error::duplicate_field("houseJson"));
                            }
                            scene__ = map_.next_value::<::std::option::Option<_>>()?.map(scene_spec::Scene::HouseJson);
                        }
                        GeneratedField::SceneId => {
                            if scene__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sceneId"));
                            }
                            scene__ = map_.next_value::<::std::option::Option<_>>()?.map(scene_spec::Scene::SceneId);
                        }
                    }
                }
                Ok(SceneSpec {
                    floor: floor__.unwrap_or_default(),
                    scene: scene__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SceneSpec", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for ScoredFrame {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.frame_index != 0 {
            len += 1;
        }
        if self.score != 0. {
            len += 1;
        }
        if self.world_from_camera.is_some() {
            len += 1;
        }
        if self.image.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.ScoredFrame", len)?;
        if self.frame_index != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("frameIndex", ToString::to_string(&self.frame_index).as_str())?;
        }
        if self.score != 0. {
            struct_ser.serialize_field("score", &self.score)?;
        }
        if let Some(v) = self.world_from_camera.as_ref() {
            struct_ser.serialize_field("worldFromCamera", v)?;
        }
        if let Some(v) = self.image.as_ref() {
            struct_ser.serialize_field("image", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for ScoredFrame {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "frame_index",
            "frameIndex",
            "score",
            "world_from_camera",
            "worldFromCamera",
            "image",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            FrameIndex,
            Score,
            WorldFromCamera,
            Image,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "frameIndex" | "frame_index" => Ok(GeneratedField::FrameIndex),
                            "score" => Ok(GeneratedField::Score),
                            "worldFromCamera" | "world_from_camera" => Ok(GeneratedField::WorldFromCamera),
                            "image" => Ok(GeneratedField::Image),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = ScoredFrame;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.ScoredFrame")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<ScoredFrame, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut frame_index__ = None;
                let mut score__ = None;
                let mut world_from_camera__ = None;
                let mut image__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::FrameIndex => {
                            if frame_index__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frameIndex"));
                            }
                            frame_index__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Score => {
                            if score__.is_some() {
                                return Err(serde::de::Error::duplicate_field("score"));
                            }
                            score__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::WorldFromCamera => {
                            if world_from_camera__.is_some() {
                                return Err(serde::de::Error::duplicate_field("worldFromCamera"));
                            }
                            world_from_camera__ = map_.next_value()?;
                        }
                        GeneratedField::Image => {
                            if image__.is_some() {
                                return Err(serde::de::Error::duplicate_field("image"));
                            }
                            image__ = map_.next_value()?;
                        }
                    }
                }
                Ok(ScoredFrame {
                    frame_index: frame_index__.unwrap_or_default(),
                    score: score__.unwrap_or_default(),
                    world_from_camera: world_from_camera__,
                    image: image__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.ScoredFrame", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SegmentRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.rgb.is_some() {
            len += 1;
        }
        if self.depth.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SegmentRequest", len)?;
        if let Some(v) = self.rgb.as_ref() {
            struct_ser.serialize_field("rgb", v)?;
        }
        if let Some(v) = self.depth.as_ref() {
            struct_ser.serialize_field("depth", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SegmentRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "rgb",
            "depth",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Rgb,
            Depth,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "rgb" => Ok(GeneratedField::Rgb),
                            "depth" => Ok(GeneratedField::Depth),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SegmentRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SegmentRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SegmentRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut rgb__ = None;
                let mut depth__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Rgb => {
                            if rgb__.is_some() {
                                return Err(serde::de::Error::duplicate_field("rgb"));
                            }
                            rgb__ = map_.next_value()?;
                        }
                        GeneratedField::Depth => {
                            if depth__.is_some() {
                                return Err(serde::de::Error::duplicate_field("depth"));
                            }
                            depth__ = map_.next_value()?;
                        }
                    }
                }
                Ok(SegmentRequest {
                    rgb: rgb__,
                    depth: depth__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SegmentRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SegmentResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.segmentation.is_some() {
            len += 1;
        }
        if self.inference_ms != 0. {
            len += 1;
        }
        if self.decode_ms != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SegmentResponse", len)?;
        if let Some(v) = self.segmentation.as_ref() {
            struct_ser.serialize_field("segmentation", v)?;
        }
        if self.inference_ms != 0. {
            struct_ser.serialize_field("inferenceMs", &self.inference_ms)?;
        }
        if self.decode_ms != 0. {
            struct_ser.serialize_field("decodeMs", &self.decode_ms)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SegmentResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "segmentation",
            "inference_ms",
            "inferenceMs",
            "decode_ms",
            "decodeMs",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Segmentation,
            InferenceMs,
            DecodeMs,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "segmentation" => Ok(GeneratedField::Segmentation),
                            "inferenceMs" | "inference_ms" => Ok(GeneratedField::InferenceMs),
                            "decodeMs" | "decode_ms" => Ok(GeneratedField::DecodeMs),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SegmentResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SegmentResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SegmentResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut segmentation__ = None;
                let mut inference_ms__ = None;
                let mut decode_ms__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Segmentation => {
                            if segmentation__.is_some() {
                                return Err(serde::de::Error::duplicate_field("segmentation"));
                            }
                            segmentation__ = map_.next_value()?;
                        }
                        GeneratedField::InferenceMs => {
                            if inference_ms__.is_some() {
                                return Err(serde::de::Error::duplicate_field("inferenceMs"));
                            }
                            inference_ms__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::DecodeMs => {
                            if decode_ms__.is_some() {
                                return Err(serde::de::Error::duplicate_field("decodeMs"));
                            }
                            decode_ms__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(SegmentResponse {
                    segmentation: segmentation__,
                    inference_ms: inference_ms__.unwrap_or_default(),
                    decode_ms: decode_ms__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SegmentResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SegmentStreamRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.image.is_some() {
            len += 1;
        }
        if self.frame_index != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SegmentStreamRequest", len)?;
        if let Some(v) = self.image.as_ref() {
            struct_ser.serialize_field("image", v)?;
        }
        if self.frame_index != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("frameIndex", ToString::to_string(&self.frame_index).as_str())?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SegmentStreamRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "image",
            "frame_index",
            "frameIndex",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Image,
            FrameIndex,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "image" => Ok(GeneratedField::Image),
                            "frameIndex" | "frame_index" => Ok(GeneratedField::FrameIndex),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SegmentStreamRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SegmentStreamRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SegmentStreamRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut image__ = None;
                let mut frame_index__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Image => {
                            if image__.is_some() {
                                return Err(serde::de::Error::duplicate_field("image"));
                            }
                            image__ = map_.next_value()?;
                        }
                        GeneratedField::FrameIndex => {
                            if frame_index__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frameIndex"));
                            }
                            frame_index__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(SegmentStreamRequest {
                    image: image__,
                    frame_index: frame_index__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SegmentStreamRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SegmentStreamResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.result.is_some() {
            len += 1;
        }
        if self.frame_index != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SegmentStreamResponse", len)?;
        if let Some(v) = self.result.as_ref() {
            struct_ser.serialize_field("result", v)?;
        }
        if self.frame_index != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("frameIndex", ToString::to_string(&self.frame_index).as_str())?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SegmentStreamResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "result",
            "frame_index",
            "frameIndex",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Result,
            FrameIndex,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "result" => Ok(GeneratedField::Result),
                            "frameIndex" | "frame_index" => Ok(GeneratedField::FrameIndex),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SegmentStreamResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SegmentStreamResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SegmentStreamResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut result__ = None;
                let mut frame_index__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Result => {
                            if result__.is_some() {
                                return Err(serde::de::Error::duplicate_field("result"));
                            }
                            result__ = map_.next_value()?;
                        }
                        GeneratedField::FrameIndex => {
                            if frame_index__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frameIndex"));
                            }
                            frame_index__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(SegmentStreamResponse {
                    result: result__,
                    frame_index: frame_index__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SegmentStreamResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SegmentationImage {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.width != 0 {
            len += 1;
        }
        if self.height != 0 {
            len += 1;
        }
        if !self.data.is_empty() {
            len += 1;
        }
        if !self.labels.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SegmentationImage", len)?;
        if self.width != 0 {
            struct_ser.serialize_field("width", &self.width)?;
        }
        if self.height != 0 {
            struct_ser.serialize_field("height", &self.height)?;
        }
        if !self.data.is_empty() {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("data", pbjson::private::base64::encode(&self.data).as_str())?;
        }
        if !self.labels.is_empty() {
            struct_ser.serialize_field("labels", &self.labels)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SegmentationImage {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "width",
            "height",
            "data",
            "labels",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Width,
            Height,
            Data,
            Labels,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "width" => Ok(GeneratedField::Width),
                            "height" => Ok(GeneratedField::Height),
                            "data" => Ok(GeneratedField::Data),
                            "labels" => Ok(GeneratedField::Labels),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SegmentationImage;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SegmentationImage")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SegmentationImage, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut width__ = None;
                let mut height__ = None;
                let mut data__ = None;
                let mut labels__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Width => {
                            if width__.is_some() {
                                return Err(serde::de::Error::duplicate_field("width"));
                            }
                            width__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Height => {
                            if height__.is_some() {
                                return Err(serde::de::Error::duplicate_field("height"));
                            }
                            height__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Data => {
                            if data__.is_some() {
                                return Err(serde::de::Error::duplicate_field("data"));
                            }
                            data__ = 
                                Some(map_.next_value::<::pbjson::private::BytesDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Labels => {
                            if labels__.is_some() {
                                return Err(serde::de::Error::duplicate_field("labels"));
                            }
                            labels__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(SegmentationImage {
                    width: width__.unwrap_or_default(),
                    height: height__.unwrap_or_default(),
                    data: data__.unwrap_or_default(),
                    labels: labels__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SegmentationImage", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SensorFrame {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.index != 0 {
            len += 1;
        }
        if self.timestamp_ns != 0 {
            len += 1;
        }
        if self.world_from_camera.is_some() {
            len += 1;
        }
        if self.intrinsics.is_some() {
            len += 1;
        }
        if self.rgb.is_some() {
            len += 1;
        }
        if self.depth.is_some() {
            len += 1;
        }
        if self.segmentation.is_some() {
            len += 1;
        }
        if self.agent_pose.is_some() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SensorFrame", len)?;
        if self.index != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("index", ToString::to_string(&self.index).as_str())?;
        }
        if self.timestamp_ns != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("timestampNs", ToString::to_string(&self.timestamp_ns).as_str())?;
        }
        if let Some(v) = self.world_from_camera.as_ref() {
            struct_ser.serialize_field("worldFromCamera", v)?;
        }
        if let Some(v) = self.intrinsics.as_ref() {
            struct_ser.serialize_field("intrinsics", v)?;
        }
        if let Some(v) = self.rgb.as_ref() {
            struct_ser.serialize_field("rgb", v)?;
        }
        if let Some(v) = self.depth.as_ref() {
            struct_ser.serialize_field("depth", v)?;
        }
        if let Some(v) = self.segmentation.as_ref() {
            struct_ser.serialize_field("segmentation", v)?;
        }
        if let Some(v) = self.agent_pose.as_ref() {
            struct_ser.serialize_field("agentPose", v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SensorFrame {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "index",
            "timestamp_ns",
            "timestampNs",
            "world_from_camera",
            "worldFromCamera",
            "intrinsics",
            "rgb",
            "depth",
            "segmentation",
            "agent_pose",
            "agentPose",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Index,
            TimestampNs,
            WorldFromCamera,
            Intrinsics,
            Rgb,
            Depth,
            Segmentation,
            AgentPose,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "index" => Ok(GeneratedField::Index),
                            "timestampNs" | "timestamp_ns" => Ok(GeneratedField::TimestampNs),
                            "worldFromCamera" | "world_from_camera" => Ok(GeneratedField::WorldFromCamera),
                            "intrinsics" => Ok(GeneratedField::Intrinsics),
                            "rgb" => Ok(GeneratedField::Rgb),
                            "depth" => Ok(GeneratedField::Depth),
                            "segmentation" => Ok(GeneratedField::Segmentation),
                            "agentPose" | "agent_pose" => Ok(GeneratedField::AgentPose),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SensorFrame;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SensorFrame")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SensorFrame, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut index__ = None;
                let mut timestamp_ns__ = None;
                let mut world_from_camera__ = None;
                let mut intrinsics__ = None;
                let mut rgb__ = None;
                let mut depth__ = None;
                let mut segmentation__ = None;
                let mut agent_pose__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Index => {
                            if index__.is_some() {
                                return Err(serde::de::Error::duplicate_field("index"));
                            }
                            index__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::TimestampNs => {
                            if timestamp_ns__.is_some() {
                                return Err(serde::de::Error::duplicate_field("timestampNs"));
                            }
                            timestamp_ns__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::WorldFromCamera => {
                            if world_from_camera__.is_some() {
                                return Err(serde::de::Error::duplicate_field("worldFromCamera"));
                            }
                            world_from_camera__ = map_.next_value()?;
                        }
                        GeneratedField::Intrinsics => {
                            if intrinsics__.is_some() {
                                return Err(serde::de::Error::duplicate_field("intrinsics"));
                            }
                            intrinsics__ = map_.next_value()?;
                        }
                        GeneratedField::Rgb => {
                            if rgb__.is_some() {
                                return Err(serde::de::Error::duplicate_field("rgb"));
                            }
                            rgb__ = map_.next_value()?;
                        }
                        GeneratedField::Depth => {
                            if depth__.is_some() {
                                return Err(serde::de::Error::duplicate_field("depth"));
                            }
                            depth__ = map_.next_value()?;
                        }
                        GeneratedField::Segmentation => {
                            if segmentation__.is_some() {
                                return Err(serde::de::Error::duplicate_field("segmentation"));
                            }
                            segmentation__ = map_.next_value()?;
                        }
                        GeneratedField::AgentPose => {
                            if agent_pose__.is_some() {
                                return Err(serde::de::Error::duplicate_field("agentPose"));
                            }
                            agent_pose__ = map_.next_value()?;
                        }
                    }
                }
                Ok(SensorFrame {
                    index: index__.unwrap_or_default(),
                    timestamp_ns: timestamp_ns__.unwrap_or_default(),
                    world_from_camera: world_from_camera__,
                    intrinsics: intrinsics__,
                    rgb: rgb__,
                    depth: depth__,
                    segmentation: segmentation__,
                    agent_pose: agent_pose__,
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SensorFrame", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SetRoomLabelsRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        if !self.labels.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SetRoomLabelsRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        if !self.labels.is_empty() {
            struct_ser.serialize_field("labels", &self.labels)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SetRoomLabelsRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
            "labels",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
            Labels,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            "labels" => Ok(GeneratedField::Labels),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SetRoomLabelsRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SetRoomLabelsRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SetRoomLabelsRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                let mut labels__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Labels => {
                            if labels__.is_some() {
                                return Err(serde::de::Error::duplicate_field("labels"));
                            }
                            labels__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(SetRoomLabelsRequest {
                    session_id: session_id__.unwrap_or_default(),
                    labels: labels__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SetRoomLabelsRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for SetRoomLabelsResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.graph_version != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.SetRoomLabelsResponse", len)?;
        if self.graph_version != 0 {
            #[allow(clippy::needless_borrow)]
            #[allow(clippy::needless_borrows_for_generic_args)]
            struct_ser.serialize_field("graphVersion", ToString::to_string(&self.graph_version).as_str())?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for SetRoomLabelsResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "graph_version",
            "graphVersion",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            GraphVersion,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "graphVersion" | "graph_version" => Ok(GeneratedField::GraphVersion),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = SetRoomLabelsResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.SetRoomLabelsResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<SetRoomLabelsResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut graph_version__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::GraphVersion => {
                            if graph_version__.is_some() {
                                return Err(serde::de::Error::duplicate_field("graphVersion"));
                            }
                            graph_version__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(SetRoomLabelsResponse {
                    graph_version: graph_version__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.SetRoomLabelsResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for StageLatency {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.stage.is_empty() {
            len += 1;
        }
        if self.total_ms != 0. {
            len += 1;
        }
        if self.calls != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.StageLatency", len)?;
        if !self.stage.is_empty() {
            struct_ser.serialize_field("stage", &self.stage)?;
        }
        if self.total_ms != 0. {
            struct_ser.serialize_field("totalMs", &self.total_ms)?;
        }
        if self.calls != 0 {
            struct_ser.serialize_field("calls", &self.calls)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for StageLatency {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "stage",
            "total_ms",
            "totalMs",
            "calls",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Stage,
            TotalMs,
            Calls,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "stage" => Ok(GeneratedField::Stage),
                            "totalMs" | "total_ms" => Ok(GeneratedField::TotalMs),
                            "calls" => Ok(GeneratedField::Calls),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = StageLatency;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.StageLatency")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<StageLatency, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut stage__ = None;
                let mut total_ms__ = None;
                let mut calls__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Stage => {
                            if stage__.is_some() {
                                return Err(serde::de::Error::duplicate_field("stage"));
                            }
                            stage__ = Some(map_.next_value()?);
                        }
                        GeneratedField::TotalMs => {
                            if total_ms__.is_some() {
                                return Err(serde::de::Error::duplicate_field("totalMs"));
                            }
                            total_ms__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Calls => {
                            if calls__.is_some() {
                                return Err(serde::de::Error::duplicate_field("calls"));
                            }
                            calls__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(StageLatency {
                    stage: stage__.unwrap_or_default(),
                    total_ms: total_ms__.unwrap_or_default(),
                    calls: calls__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.StageLatency", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for StepStarted {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.step != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.StepStarted", len)?;
        if self.step != 0 {
            struct_ser.serialize_field("step", &self.step)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for StepStarted {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "step",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Step,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "step" => Ok(GeneratedField::Step),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = StepStarted;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.StepStarted")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<StepStarted, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut step__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Step => {
                            if step__.is_some() {
                                return Err(serde::de::Error::duplicate_field("step"));
                            }
                            step__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(StepStarted {
                    step: step__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.StepStarted", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for Task {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.question.is_empty() {
            len += 1;
        }
        if !self.choices.is_empty() {
            len += 1;
        }
        if !self.keywords.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.Task", len)?;
        if !self.question.is_empty() {
            struct_ser.serialize_field("question", &self.question)?;
        }
        if !self.choices.is_empty() {
            struct_ser.serialize_field("choices", &self.choices)?;
        }
        if !self.keywords.is_empty() {
            struct_ser.serialize_field("keywords", &self.keywords)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for Task {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "question",
            "choices",
            "keywords",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Question,
            Choices,
            Keywords,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "question" => Ok(GeneratedField::Question),
                            "choices" => Ok(GeneratedField::Choices),
                            "keywords" => Ok(GeneratedField::Keywords),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = Task;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.Task")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<Task, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut question__ = None;
                let mut choices__ = None;
                let mut keywords__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Question => {
                            if question__.is_some() {
                                return Err(serde::de::Error::duplicate_field("question"));
                            }
                            question__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Choices => {
                            if choices__.is_some() {
                                return Err(serde::de::Error::duplicate_field("choices"));
                            }
                            choices__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Keywords => {
                            if keywords__.is_some() {
                                return Err(serde::de::Error::duplicate_field("keywords"));
                            }
                            keywords__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(Task {
                    question: question__.unwrap_or_default(),
                    choices: choices__.unwrap_or_default(),
                    keywords: keywords__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.Task", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for TopKRequest {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.session_id.is_empty() {
            len += 1;
        }
        if self.task.is_some() {
            len += 1;
        }
        if self.k != 0 {
            len += 1;
        }
        if self.layout != 0 {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.TopKRequest", len)?;
        if !self.session_id.is_empty() {
            struct_ser.serialize_field("sessionId", &self.session_id)?;
        }
        if let Some(v) = self.task.as_ref() {
            struct_ser.serialize_field("task", v)?;
        }
        if self.k != 0 {
            struct_ser.serialize_field("k", &self.k)?;
        }
        if self.layout != 0 {
            let v = ImageLayout::try_from(self.layout)
                .map_err(|_| serde::ser::Error::custom(format!("Invalid variant {}", self.layout)))?;
            struct_ser.serialize_field("layout", &v)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for TopKRequest {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "session_id",
            "sessionId",
            "task",
            "k",
            "layout",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            SessionId,
            Task,
            K,
            Layout,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "sessionId" | "session_id" => Ok(GeneratedField::SessionId),
                            "task" => Ok(GeneratedField::Task),
                            "k" => Ok(GeneratedField::K),
                            "layout" => Ok(GeneratedField::Layout),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = TopKRequest;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.TopKRequest")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<TopKRequest, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut session_id__ = None;
                let mut task__ = None;
                let mut k__ = None;
                let mut layout__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::SessionId => {
                            if session_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("sessionId"));
                            }
                            session_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Task => {
                            if task__.is_some() {
                                return Err(serde::de::Error::duplicate_field("task"));
                            }
                            task__ = map_.next_value()?;
                        }
                        GeneratedField::K => {
                            if k__.is_some() {
                                return Err(serde::de::Error::duplicate_field("k"));
                            }
                            k__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Layout => {
                            if layout__.is_some() {
                                return Err(serde::de::Error::duplicate_field("layout"));
                            }
                            layout__ = Some(map_.next_value::<ImageLayout>()? as i32);
                        }
                    }
                }
                Ok(TopKRequest {
                    session_id: session_id__.unwrap_or_default(),
                    task: task__,
                    k: k__.unwrap_or_default(),
                    layout: layout__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.TopKRequest", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for TopKResponse {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if !self.frames.is_empty() {
            len += 1;
        }
        if self.current_view.is_some() {
            len += 1;
        }
        if self.composite.is_some() {
            len += 1;
        }
        if !self.query.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.TopKResponse", len)?;
        if !self.frames.is_empty() {
            struct_ser.serialize_field("frames", &self.frames)?;
        }
        if let Some(v) = self.current_view.as_ref() {
            struct_ser.serialize_field("currentView", v)?;
        }
        if let Some(v) = self.composite.as_ref() {
            struct_ser.serialize_field("composite", v)?;
        }
        if !self.query.is_empty() {
            struct_ser.serialize_field("query", &self.query)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for TopKResponse {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "frames",
            "current_view",
            "currentView",
            "composite",
            "query",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Frames,
            CurrentView,
            Composite,
            Query,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "frames" => Ok(GeneratedField::Frames),
                            "currentView" | "current_view" => Ok(GeneratedField::CurrentView),
                            "composite" => Ok(GeneratedField::Composite),
                            "query" => Ok(GeneratedField::Query),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = TopKResponse;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.TopKResponse")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<TopKResponse, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut frames__ = None;
                let mut current_view__ = None;
                let mut composite__ = None;
                let mut query__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Frames => {
                            if frames__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frames"));
                            }
                            frames__ = Some(map_.next_value()?);
                        }
                        GeneratedField::CurrentView => {
                            if current_view__.is_some() {
                                return Err(serde::de::Error::duplicate_field("currentView"));
                            }
                            current_view__ = map_.next_value()?;
                        }
                        GeneratedField::Composite => {
                            if composite__.is_some() {
                                return Err(serde::de::Error::duplicate_field("composite"));
                            }
                            composite__ = map_.next_value()?;
                        }
                        GeneratedField::Query => {
                            if query__.is_some() {
                                return Err(serde::de::Error::duplicate_field("query"));
                            }
                            query__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(TopKResponse {
                    frames: frames__.unwrap_or_default(),
                    current_view: current_view__,
                    composite: composite__,
                    query: query__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.TopKResponse", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for TrajectoryExecuted {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.step != 0 {
            len += 1;
        }
        if !self.target_id.is_empty() {
            len += 1;
        }
        if self.frames != 0 {
            len += 1;
        }
        if self.length_m != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.TrajectoryExecuted", len)?;
        if self.step != 0 {
            struct_ser.serialize_field("step", &self.step)?;
        }
        if !self.target_id.is_empty() {
            struct_ser.serialize_field("targetId", &self.target_id)?;
        }
        if self.frames != 0 {
            struct_ser.serialize_field("frames", &self.frames)?;
        }
        if self.length_m != 0. {
            struct_ser.serialize_field("lengthM", &self.length_m)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for TrajectoryExecuted {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "step",
            "target_id",
            "targetId",
            "frames",
            "length_m",
            "lengthM",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            Step,
            TargetId,
            Frames,
            LengthM,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "step" => Ok(GeneratedField::Step),
                            "targetId" | "target_id" => Ok(GeneratedField::TargetId),
                            "frames" => Ok(GeneratedField::Frames),
                            "lengthM" | "length_m" => Ok(GeneratedField::LengthM),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = TrajectoryExecuted;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.TrajectoryExecuted")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<TrajectoryExecuted, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut step__ = None;
                let mut target_id__ = None;
                let mut frames__ = None;
                let mut length_m__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::Step => {
                            if step__.is_some() {
                                return Err(serde::de::Error::duplicate_field("step"));
                            }
                            step__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::TargetId => {
                            if target_id__.is_some() {
                                return Err(serde::de::Error::duplicate_field("targetId"));
                            }
                            target_id__ = Some(map_.next_value()?);
                        }
                        GeneratedField::Frames => {
                            if frames__.is_some() {
                                return Err(serde::de::Error::duplicate_field("frames"));
                            }
                            frames__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::LengthM => {
                            if length_m__.is_some() {
                                return Err(serde::de::Error::duplicate_field("lengthM"));
                            }
                            length_m__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(TrajectoryExecuted {
                    step: step__.unwrap_or_default(),
                    target_id: target_id__.unwrap_or_default(),
                    frames: frames__.unwrap_or_default(),
                    length_m: length_m__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.TrajectoryExecuted", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for Usage {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.prompt_tokens != 0 {
            len += 1;
        }
        if self.completion_tokens != 0 {
            len += 1;
        }
        if self.latency_ms != 0. {
            len += 1;
        }
        if self.attempts != 0 {
            len += 1;
        }
        if !self.model.is_empty() {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.Usage", len)?;
        if self.prompt_tokens != 0 {
            struct_ser.serialize_field("promptTokens", &self.prompt_tokens)?;
        }
        if self.completion_tokens != 0 {
            struct_ser.serialize_field("completionTokens", &self.completion_tokens)?;
        }
        if self.latency_ms != 0. {
            struct_ser.serialize_field("latencyMs", &self.latency_ms)?;
        }
        if self.attempts != 0 {
            struct_ser.serialize_field("attempts", &self.attempts)?;
        }
        if !self.model.is_empty() {
            struct_ser.serialize_field("model", &self.model)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for Usage {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "prompt_tokens",
            "promptTokens",
            "completion_tokens",
            "completionTokens",
            "latency_ms",
            "latencyMs",
            "attempts",
            "model",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            PromptTokens,
            CompletionTokens,
            LatencyMs,
            Attempts,
            Model,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "promptTokens" | "prompt_tokens" => Ok(GeneratedField::PromptTokens),
                            "completionTokens" | "completion_tokens" => Ok(GeneratedField::CompletionTokens),
                            "latencyMs" | "latency_ms" => Ok(GeneratedField::LatencyMs),
                            "attempts" => Ok(GeneratedField::Attempts),
                            "model" => Ok(GeneratedField::Model),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = Usage;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.Usage")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<Usage, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut prompt_tokens__ = None;
                let mut completion_tokens__ = None;
                let mut latency_ms__ = None;
                let mut attempts__ = None;
                let mut model__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::PromptTokens => {
                            if prompt_tokens__.is_some() {
                                return Err(serde::de::Error::duplicate_field("promptTokens"));
                            }
                            prompt_tokens__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::CompletionTokens => {
                            if completion_tokens__.is_some() {
                                return Err(serde::de::Error::duplicate_field("completionTokens"));
                            }
                            completion_tokens__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::LatencyMs => {
                            if latency_ms__.is_some() {
                                return Err(serde::de::Error::duplicate_field("latencyMs"));
                            }
                            latency_ms__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Attempts => {
                            if attempts__.is_some() {
                                return Err(serde::de::Error::duplicate_field("attempts"));
                            }
                            attempts__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Model => {
                            if model__.is_some() {
                                return Err(serde::de::Error::duplicate_field("model"));
                            }
                            model__ = Some(map_.next_value()?);
                        }
                    }
                }
                Ok(Usage {
                    prompt_tokens: prompt_tokens__.unwrap_or_default(),
                    completion_tokens: completion_tokens__.unwrap_or_default(),
                    latency_ms: latency_ms__.unwrap_or_default(),
                    attempts: attempts__.unwrap_or_default(),
                    model: model__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.Usage", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for Variant {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        let variant = match self {
            Self::Unspecified => "VARIANT_UNSPECIFIED",
            Self::Full => "VARIANT_FULL",
            Self::SceneGraphOnly => "VARIANT_SCENE_GRAPH_ONLY",
            Self::VisionOnly => "VARIANT_VISION_ONLY",
            Self::NoEnrichment => "VARIANT_NO_ENRICHMENT",
            Self::CurrentView => "VARIANT_CURRENT_VIEW",
            Self::MapFirst => "VARIANT_MAP_FIRST",
        };
        serializer.serialize_str(variant)
    }
}
impl<'de> serde::Deserialize<'de> for Variant {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "VARIANT_UNSPECIFIED",
            "VARIANT_FULL",
            "VARIANT_SCENE_GRAPH_ONLY",
            "VARIANT_VISION_ONLY",
            "VARIANT_NO_ENRICHMENT",
            "VARIANT_CURRENT_VIEW",
            "VARIANT_MAP_FIRST",
        ];

        struct GeneratedVisitor;

        impl serde::de::Visitor<'_> for GeneratedVisitor {
            type Value = Variant;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(formatter, "expected one of: {:?}", &FIELDS)
            }

            fn visit_i64<E>(self, v: i64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Signed(v), &self)
                    })
            }

            fn visit_u64<E>(self, v: u64) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                i32::try_from(v)
                    .ok()
                    .and_then(|x| x.try_into().ok())
                    .ok_or_else(|| {
                        serde::de::Error::invalid_value(serde::de::Unexpected::Unsigned(v), &self)
                    })
            }

            fn visit_str<E>(self, value: &str) -> std::result::Result<Self::Value, E>
            where
                E: serde::de::Error,
            {
                match value {
                    "VARIANT_UNSPECIFIED" => Ok(Variant::Unspecified),
                    "VARIANT_FULL" => Ok(Variant::Full),
                    "VARIANT_SCENE_GRAPH_ONLY" => Ok(Variant::SceneGraphOnly),
                    "VARIANT_VISION_ONLY" => Ok(Variant::VisionOnly),
                    "VARIANT_NO_ENRICHMENT" => Ok(Variant::NoEnrichment),
                    "VARIANT_CURRENT_VIEW" => Ok(Variant::CurrentView),
                    "VARIANT_MAP_FIRST" => Ok(Variant::MapFirst),
                    _ => Err(serde::de::Error::unknown_variant(value, FIELDS)),
                }
            }
        }
        deserializer.deserialize_any(GeneratedVisitor)
    }
}
impl serde::Serialize for Vec2 {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.x != 0. {
            len += 1;
        }
        if self.y != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.Vec2", len)?;
        if self.x != 0. {
            struct_ser.serialize_field("x", &self.x)?;
        }
        if self.y != 0. {
            struct_ser.serialize_field("y", &self.y)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for Vec2 {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "x",
            "y",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            X,
            Y,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "x" => Ok(GeneratedField::X),
                            "y" => Ok(GeneratedField::Y),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = Vec2;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.Vec2")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<Vec2, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut x__ = None;
                let mut y__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::X => {
                            if x__.is_some() {
                                return Err(serde::de::Error::duplicate_field("x"));
                            }
                            x__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Y => {
                            if y__.is_some() {
                                return Err(serde::de::Error::duplicate_field("y"));
                            }
                            y__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(Vec2 {
                    x: x__.unwrap_or_default(),
                    y: y__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.Vec2", FIELDS, GeneratedVisitor)
    }
}
impl serde::Serialize for Vec3 {
    #[allow(deprecated)]
    fn serialize<S>(&self, serializer: S) -> std::result::Result<S::Ok, S::Error>
    where
        S: serde::Serializer,
    {
        use serde::ser::SerializeStruct;
        let mut len = 0;
        if self.x != 0. {
            len += 1;
        }
        if self.y != 0. {
            len += 1;
        }
        if self.z != 0. {
            len += 1;
        }
        let mut struct_ser = serializer.serialize_struct("grapheqa.v1.Vec3", len)?;
        if self.x != 0. {
            struct_ser.serialize_field("x", &self.x)?;
        }
        if self.y != 0. {
            struct_ser.serialize_field("y", &self.y)?;
        }
        if self.z != 0. {
            struct_ser.serialize_field("z", &self.z)?;
        }
        struct_ser.end()
    }
}
impl<'de> serde::Deserialize<'de> for Vec3 {
    #[allow(deprecated)]
    fn deserialize<D>(deserializer: D) -> std::result::Result<Self, D::Error>
    where
        D: serde::Deserializer<'de>,
    {
        const FIELDS: &[&str] = &[
            "x",
            "y",
            "z",
        ];

        #[allow(clippy::enum_variant_names)]
        enum GeneratedField {
            X,
            Y,
            Z,
        }
        impl<'de> serde::Deserialize<'de> for GeneratedField {
            fn deserialize<D>(deserializer: D) -> std::result::Result<GeneratedField, D::Error>
            where
                D: serde::Deserializer<'de>,
            {
                struct GeneratedVisitor;

                impl serde::de::Visitor<'_> for GeneratedVisitor {
                    type Value = GeneratedField;

                    fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        write!(formatter, "expected one of: {:?}", &FIELDS)
                    }

                    #[allow(unused_variables)]
                    fn visit_str<E>(self, value: &str) -> std::result::Result<GeneratedField, E>
                    where
                        E: serde::de::Error,
                    {
                        match value {
                            "x" => Ok(GeneratedField::X),
                            "y" => Ok(GeneratedField::Y),
                            "z" => Ok(GeneratedField::Z),
                            _ => Err(serde::de::Error::unknown_field(value, FIELDS)),
                        }
                    }
                }
                deserializer.deserialize_identifier(GeneratedVisitor)
            }
        }
        struct GeneratedVisitor;
        impl<'de> serde::de::Visitor<'de> for GeneratedVisitor {
            type Value = Vec3;

            fn expecting(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                formatter.write_str("struct grapheqa.v1.Vec3")
            }

            fn visit_map<V>(self, mut map_: V) -> std::result::Result<Vec3, V::Error>
                where
                    V: serde::de::MapAccess<'de>,
            {
                let mut x__ = None;
                let mut y__ = None;
                let mut z__ = None;
                while let Some(k) = map_.next_key()? {
                    match k {
                        GeneratedField::X => {
                            if x__.is_some() {
                                return Err(serde::de::Error::duplicate_field("x"));
                            }
                            x__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Y => {
                            if y__.is_some() {
                                return Err(serde::de::Error::duplicate_field("y"));
                            }
                            y__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                        GeneratedField::Z => {
                            if z__.is_some() {
                                return Err(serde::de::Error::duplicate_field("z"));
                            }
                            z__ = 
                                Some(map_.next_value::<::pbjson::private::NumberDeserialize<_>>()?.0)
                            ;
                        }
                    }
                }
                Ok(Vec3 {
                    x: x__.unwrap_or_default(),
                    y: y__.unwrap_or_default(),
                    z: z__.unwrap_or_default(),
                })
            }
        }
        deserializer.deserialize_struct("grapheqa.v1.Vec3", FIELDS, GeneratedVisitor)
    }
}
